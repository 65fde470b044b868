# walkmate_add_module(<name> [USES <module>...] [DEPS <imported target>...])
#   Builds src/<name>/*.cpp into the object library walkmate_<name>. Public headers live in
#   include/walkmate/<name>/, internals stay in src/ (included as "<name>/file.hpp").
set(WALKMATE_MODULES "" CACHE INTERNAL "")
function(walkmate_add_module name)
  cmake_parse_arguments(ARG "" "" "USES;DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp")
  set(target walkmate_${name})
  if(NOT sources)
    # Headers only (or not written yet): an object library over an empty generated file keeps
    # USES, compile options and the library's object list working the same way.
    set(empty "${CMAKE_CURRENT_BINARY_DIR}/walkmate_${name}_empty.cpp")
    file(WRITE "${empty}" "// walkmate module '${name}' has no sources yet\n")
    set(sources "${empty}")
  endif()
  add_library(${target} OBJECT ${sources})
  target_include_directories(${target}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_definitions(${target} PRIVATE WALKMATE_BUILDING_LIBRARY)
  target_link_libraries(${target} PRIVATE walkmate_warnings)
  foreach(use IN LISTS ARG_USES)
    target_link_libraries(${target} PUBLIC walkmate_${use})
  endforeach()
  target_link_libraries(${target} PUBLIC ${ARG_DEPS})
  set_property(TARGET ${target} PROPERTY WALKMATE_USES ${ARG_USES})
  set(WALKMATE_MODULES ${WALKMATE_MODULES} ${name} CACHE INTERNAL "")
endfunction()

# All modules a module needs, itself included, in link order (used by tests).
function(walkmate_module_closure out)
  set(result "")
  set(todo ${ARGN})
  while(todo)
    list(POP_FRONT todo m)
    if(NOT m IN_LIST result)
      list(APPEND result ${m})
      get_property(uses TARGET walkmate_${m} PROPERTY WALKMATE_USES)
      list(APPEND todo ${uses})
    endif()
  endwhile()
  set(${out} ${result} PARENT_SCOPE)
endfunction()

# walkmate_add_test(<name> MODULES <module>... [SOURCES <files>] [LABELS <labels>] [RUN_SERIAL])
#   A gtest executable linking the object files of the modules it tests (and what they use), so
#   it can also test internals in src/. Each TEST() becomes its own CTest test. RUN_SERIAL: its
#   tests run alone (closed loops with the planner on its own thread, which on the robot has a
#   core; beside another test the corridor comes late and the walk is another walk).
function(walkmate_add_test name)
  cmake_parse_arguments(ARG "RUN_SERIAL" "TIMEOUT" "MODULES;SOURCES;LABELS" ${ARGN})
  walkmate_module_closure(mods ${ARG_MODULES})
  add_executable(${name} ${ARG_SOURCES})
  foreach(m IN LISTS mods)
    target_link_libraries(${name} PRIVATE walkmate_${m})
  endforeach()
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE walkmate_warnings GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    WALKMATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" WALKMATE_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  set(serial FALSE)
  if(ARG_RUN_SERIAL)
    set(serial TRUE)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "${ARG_LABELS}" RUN_SERIAL ${serial})
endfunction()

# walkmate_link_module_objects(<library> <module>...)
#   Puts the modules' object files into <library> and links their external dependencies
#   (privately into a shared library, which records them; publicly from a static one).
function(walkmate_link_module_objects library)
  get_target_property(type ${library} TYPE)
  set(scope PRIVATE)
  if(type STREQUAL "STATIC_LIBRARY")
    set(scope PUBLIC)
  endif()
  foreach(m IN LISTS ARGN)
    target_sources(${library} PRIVATE $<TARGET_OBJECTS:walkmate_${m}>)
    get_target_property(deps walkmate_${m} INTERFACE_LINK_LIBRARIES)
    foreach(d IN LISTS deps)
      if(d AND NOT d MATCHES "walkmate_")
        target_link_libraries(${library} ${scope} ${d})
      endif()
    endforeach()
  endforeach()
endfunction()

# walkmate_export_only_public_symbols(<shared library> <module>...)
#   Exports from the shared library only walkmate's own symbols outside its internal namespaces
#   (*_detail, detail, yaml, svg): a version script listed from the modules' object files at build
#   time, so that a new internal function is hidden without anyone listing it.
function(walkmate_export_only_public_symbols library)
  set(objects "")
  foreach(m IN LISTS ARGN)
    list(APPEND objects $<TARGET_OBJECTS:walkmate_${m}>)
  endforeach()
  set(script ${CMAKE_CURRENT_BINARY_DIR}/${library}.exports.map)
  add_custom_command(OUTPUT ${script}
    COMMAND bash ${PROJECT_SOURCE_DIR}/cmake/export_symbols.sh ${script} ${objects}
    DEPENDS ${objects} ${PROJECT_SOURCE_DIR}/cmake/export_symbols.sh
    COMMAND_EXPAND_LISTS VERBATIM
    COMMENT "Listing the public symbols of ${library}")
  add_custom_target(${library}_exports DEPENDS ${script})
  foreach(m IN LISTS ARGN)
    add_dependencies(${library}_exports walkmate_${m})
  endforeach()
  add_dependencies(${library} ${library}_exports)
  target_link_options(${library} PRIVATE "LINKER:--version-script=${script}")
  set_property(TARGET ${library} APPEND PROPERTY LINK_DEPENDS ${script})
endfunction()
