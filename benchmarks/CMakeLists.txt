find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(benchmark REQUIRED)

# walkmate-bench: the corridor benchmark CLI (docs/scenarios.md). One file per subcommand in
# bench/ (cmd_<name>.cpp registers itself in main.cpp); the logic lives in the library.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
add_executable(walkmate-bench ${bench_sources})
target_link_libraries(walkmate-bench PRIVATE walkmate::bench walkmate_warnings CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(walkmate-bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(walkmate-bench PRIVATE WALKMATE_VERSION="${PROJECT_VERSION}"
  WALKMATE_DEFAULT_SUITE="${PROJECT_SOURCE_DIR}/maps/scenarios")
install(TARGETS walkmate-bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(WALKMATE_BUILD_TESTS)
  add_test(NAME bench_cli_exit_codes COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:walkmate-bench>
    -DSUITE=${PROJECT_SOURCE_DIR}/maps/scenarios -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_exit_codes
    -P ${CMAKE_CURRENT_SOURCE_DIR}/bench/cli_exit_codes.cmake)
  set_tests_properties(bench_cli_exit_codes PROPERTIES TIMEOUT 300 LABELS bench)
  # The HTML report in a real headless browser (Debian's chromium, from scripts/install-deps.sh).
  find_program(WALKMATE_CHROMIUM NAMES chromium chromium-browser google-chrome)
  add_test(NAME bench_report_in_browser COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:walkmate-bench>
    -DCHROME=${WALKMATE_CHROMIUM} -DSUITE=${PROJECT_SOURCE_DIR}/maps/scenarios
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/report_in_browser -P ${CMAKE_CURRENT_SOURCE_DIR}/bench/report_in_browser.cmake)
  set_tests_properties(bench_report_in_browser PROPERTIES TIMEOUT 600 LABELS bench)
  add_test(NAME bench_version COMMAND walkmate-bench --version)
  set_tests_properties(bench_version PROPERTIES PASS_REGULAR_EXPRESSION "^walkmate-bench ${PROJECT_VERSION}\n$" LABELS bench)
endif()

# walkmate_add_micro_benchmark(<name> MODULES <module>... SOURCES <files>)
#   A Google Benchmark executable over the object files of the modules it measures.
function(walkmate_add_micro_benchmark name)
  cmake_parse_arguments(ARG "" "" "MODULES;SOURCES" ${ARGN})
  walkmate_module_closure(mods ${ARG_MODULES})
  add_executable(${name} ${ARG_SOURCES})
  foreach(m IN LISTS mods)
    target_link_libraries(${name} PRIVATE walkmate_${m})
  endforeach()
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PRIVATE walkmate_warnings benchmark::benchmark benchmark::benchmark_main)
  target_compile_definitions(${name} PRIVATE WALKMATE_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")
endfunction()

walkmate_add_micro_benchmark(bench_compliance MODULES core SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/micro/bench_compliance.cpp)
walkmate_add_micro_benchmark(bench_blending MODULES blending clearance SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/micro/bench_blending.cpp)
# walkmate-bench-planning: the corridor planner over the six real maps (issue 8); --full for
# the long run, --log-dir for OMPL benchmark logs (Planner Arena).
walkmate_module_closure(planning_bench_modules planning)
file(GLOB planning_bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/planning/*.cpp)
add_executable(walkmate-bench-planning ${planning_bench_sources})
foreach(m IN LISTS planning_bench_modules)
  target_link_libraries(walkmate-bench-planning PRIVATE walkmate_${m})
endforeach()
target_link_libraries(walkmate-bench-planning PRIVATE walkmate_warnings CLI11::CLI11 walkmate::ompl)
target_compile_definitions(walkmate-bench-planning PRIVATE WALKMATE_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps"
  WALKMATE_VERSION="${PROJECT_VERSION}")
if(WALKMATE_BUILD_TESTS)
  # The default run (100 pairs per map, about 10 s) as a CI check of success rate, path length
  # and clearance; the timing goal is judged by running the program itself (not under CI load).
  add_test(NAME bench_planning_maps COMMAND walkmate-bench-planning --ignore-time)
  set_tests_properties(bench_planning_maps PROPERTIES TIMEOUT 120 LABELS "planning;benchmark")
  add_test(NAME bench_planning_version COMMAND walkmate-bench-planning --version)
  set_tests_properties(bench_planning_version PROPERTIES
    PASS_REGULAR_EXPRESSION "^walkmate-bench-planning ${PROJECT_VERSION}\n$" LABELS bench)
endif()
walkmate_add_micro_benchmark(bench_follow MODULES follow scenario SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/micro/bench_follow.cpp)
walkmate_add_micro_benchmark(bench_perception MODULES perception SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/micro/bench_perception.cpp)
walkmate_add_micro_benchmark(bench_safety MODULES safety SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/micro/bench_safety.cpp)
walkmate_add_micro_benchmark(bench_clearance MODULES clearance reference SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/micro/bench_clearance.cpp)
walkmate_add_micro_benchmark(bench_intent MODULES intent body SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/micro/bench_intent.cpp)
walkmate_add_micro_benchmark(bench_sim MODULES bench SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/micro/bench_sim.cpp)
target_compile_definitions(bench_sim PRIVATE WALKMATE_BENCH_SCENARIOS="${CMAKE_CURRENT_SOURCE_DIR}/scenarios")
walkmate_add_micro_benchmark(bench_grid_search MODULES planning SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/micro/bench_grid_search.cpp)
walkmate_add_micro_benchmark(bench_world_model MODULES clearance perception SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/micro/bench_world_model.cpp)
walkmate_add_micro_benchmark(bench_control_step MODULES bench controller SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/micro/bench_control_step.cpp)
# <- further micro benchmarks go here
