# Modules, bottom-up. Each module is src/<name>/*.cpp with headers in include/walkmate/<name>/.
walkmate_add_module(core DEPS yaml-cpp Eigen3::Eigen)
walkmate_add_module(map USES core)
walkmate_add_module(scenario USES core map)
walkmate_add_module(control USES core)
# <- further modules go here, bottom-up (a module may only USE modules listed above it)

# The installed library: every module's objects in one shared library.
add_library(walkmate SHARED)
add_library(walkmate::walkmate ALIAS walkmate)
foreach(m IN LISTS WALKMATE_MODULES)
  get_target_property(header_only walkmate_${m} WALKMATE_HEADER_ONLY)
  if(NOT header_only)
    target_sources(walkmate PRIVATE $<TARGET_OBJECTS:walkmate_${m}>)
  endif()
  get_target_property(deps walkmate_${m} INTERFACE_LINK_LIBRARIES)
  foreach(d IN LISTS deps)
    if(d AND NOT d MATCHES "walkmate_")
      target_link_libraries(walkmate PRIVATE ${d})
    endif()
  endforeach()
endforeach()
target_link_libraries(walkmate PRIVATE Threads::Threads)
target_include_directories(walkmate PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(walkmate PUBLIC cxx_std_17)
set_target_properties(walkmate PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME walkmate)
