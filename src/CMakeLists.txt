# Modules, bottom-up. Each module is src/<name>/*.cpp with headers in include/walkmate/<name>/.
walkmate_add_module(core DEPS yaml-cpp Eigen3::Eigen)
walkmate_add_module(map USES core DEPS PNG::PNG)
walkmate_add_module(scenario USES core map)
walkmate_add_module(perception USES core map DEPS octomap octomath)
# The step's footprint clearance runs FCL's GJK / EPA (libccd) as its narrow phase; its window
# may follow perception's OctoMap world model.
walkmate_add_module(clearance USES core map perception DEPS fcl)
# The follow law measures the person from the footprint and checks its place in the prior map.
walkmate_add_module(follow USES core map clearance DEPS Eigen3::Eigen)
walkmate_add_module(body USES core)
walkmate_add_module(intent USES core)
walkmate_add_module(control USES core map intent clearance follow)
walkmate_add_module(blending USES core control DEPS NLopt::nlopt)
walkmate_add_module(safety USES core control)
walkmate_add_module(sim USES core map scenario control body clearance)
walkmate_add_module(planning USES core map clearance DEPS walkmate::ompl Threads::Threads)
walkmate_add_module(controller USES control blending safety intent clearance planning follow perception)
find_package(nlohmann_json 3.10 REQUIRED)
walkmate_add_module(session USES core control map DEPS nlohmann_json::nlohmann_json)
walkmate_add_module(bench USES core scenario sim control controller session DEPS nlohmann_json::nlohmann_json)
target_compile_definitions(walkmate_bench PRIVATE WALKMATE_BENCH_VERSION="${PROJECT_VERSION}")
# Test oracles: raw FCL on an OctoMap, against which the analytic footprint clearance is checked.
walkmate_add_module(reference USES core map clearance DEPS fcl octomap octomath)
# <- further modules go here, bottom-up (a module may only USE modules listed above it)

# What a robot links: the modules of the running controller, in one shared library
# walkmate::walkmate. The benchmark's modules (scenario format, body model, simulator, bench) and
# the test oracles are not in it; they build into walkmate::sim and walkmate::bench below.
set(WALKMATE_ROBOT_MODULES core map clearance follow perception intent control blending safety
  planning controller session)
foreach(m IN LISTS WALKMATE_MODULES)
  if(NOT m IN_LIST WALKMATE_ROBOT_MODULES AND NOT m MATCHES "^(scenario|body|sim|bench|reference)$")
    message(FATAL_ERROR "module '${m}' is in neither the robot library nor the tools: add it to one")
  endif()
endforeach()

add_library(walkmate SHARED)
add_library(walkmate::walkmate ALIAS walkmate)
walkmate_link_module_objects(walkmate ${WALKMATE_ROBOT_MODULES})
target_link_libraries(walkmate PRIVATE Threads::Threads)
target_include_directories(walkmate PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(walkmate PUBLIC cxx_std_17)
set_target_properties(walkmate PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME walkmate)
walkmate_export_only_public_symbols(walkmate ${WALKMATE_ROBOT_MODULES})

# The simulator and the benchmark: static libraries that carry every object they need (the robot
# modules included, so they can use internals such as the strict YAML reader). Link one of them
# instead of walkmate::walkmate, never both.
set(WALKMATE_sim_TOOL_MODULES sim)
set(WALKMATE_bench_TOOL_MODULES bench perception)   # map-from-log builds an OctoMap
foreach(tool sim bench)
  walkmate_module_closure(tool_modules ${WALKMATE_${tool}_TOOL_MODULES})
  add_library(walkmate_${tool}_lib STATIC)
  add_library(walkmate::${tool} ALIAS walkmate_${tool}_lib)
  walkmate_link_module_objects(walkmate_${tool}_lib ${tool_modules})
  target_link_libraries(walkmate_${tool}_lib PRIVATE Threads::Threads)
  target_include_directories(walkmate_${tool}_lib PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
  target_compile_features(walkmate_${tool}_lib PUBLIC cxx_std_17)
endforeach()
