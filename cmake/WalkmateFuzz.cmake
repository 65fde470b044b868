# WALKMATE_FUZZ: libFuzzer harnesses for every parser and the control step (fuzz/, see
# fuzz/README.md). Clang only: the whole build gets coverage instrumentation plus ASan and UBSan
# (-fsanitize=fuzzer-no-link,address,undefined) so the fuzzer sees inside the library, and each
# harness links libFuzzer's main (-fsanitize=fuzzer). Configure a separate build folder:
#   cmake -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14 -DWALKMATE_FUZZ=ON \
#         -DWALKMATE_BUILD_TESTS=OFF -DWALKMATE_BUILD_BENCHMARKS=OFF
option(WALKMATE_FUZZ "Build the libFuzzer harnesses in fuzz/ (clang, ASan + UBSan)" OFF)
if(NOT WALKMATE_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "WALKMATE_FUZZ needs clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++-14; "
    "this build uses ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER}")
endif()
if(WALKMATE_SANITIZE)
  message(FATAL_ERROR "WALKMATE_FUZZ brings its own sanitizers; leave WALKMATE_SANITIZE empty (is '${WALKMATE_SANITIZE}')")
endif()

# Included before src/, so these reach every walkmate target.
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
add_link_options(-fsanitize=address,undefined)

# harness name -> the modules it exercises (their closure is linked, like the test executables).
set(WALKMATE_FUZZ_HARNESSES
  "map_server:map"
  "octomap:perception"
  "scenario:scenario"
  "carmen_log:perception"
  "patient_profile:intent"
  "personal_state:intent"
  "planner_config:controller"
  "sensor_layout:perception"
  "pedestrian_tracks:scenario"
  "control_step:controller,body"
  "results_json:bench")

# Defined once the modules exist (src/ is added after this file is included).
function(walkmate_add_fuzzers)
  add_custom_target(walkmate_fuzzers)
  foreach(entry IN LISTS WALKMATE_FUZZ_HARNESSES)
    string(REPLACE ":" ";" parts "${entry}")
    list(GET parts 0 name)
    list(GET parts 1 modules)
    string(REPLACE "," ";" modules "${modules}")
    walkmate_module_closure(mods ${modules})
    set(target fuzz_${name})
    add_executable(${target} ${PROJECT_SOURCE_DIR}/fuzz/fuzz_${name}.cpp)
    foreach(m IN LISTS mods)
      target_link_libraries(${target} PRIVATE walkmate_${m})
    endforeach()
    target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
    target_link_libraries(${target} PRIVATE walkmate_warnings)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
    add_dependencies(walkmate_fuzzers ${target})
  endforeach()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL walkmate_add_fuzzers)
