find_package(GTest REQUIRED)
include(GoogleTest)

# walkmate_add_module_tests(<module> [MODULES <more modules>] [TIMEOUT s] [LABELS ...])
#   tests/<module>/*.cpp -> executable test_<module>, one CTest test per TEST().
function(walkmate_add_module_tests module)
  cmake_parse_arguments(ARG "" "TIMEOUT" "MODULES;LABELS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp")
  if(NOT sources)
    return()
  endif()
  walkmate_add_test(test_${module} MODULES ${module} ${ARG_MODULES} SOURCES ${sources}
    TIMEOUT ${ARG_TIMEOUT} LABELS ${module} ${ARG_LABELS})
endfunction()

walkmate_add_module_tests(core)
walkmate_add_module_tests(map)
walkmate_add_module_tests(scenario)
walkmate_add_module_tests(control)
walkmate_add_module_tests(clearance MODULES reference)
walkmate_add_module_tests(blending MODULES clearance TIMEOUT 900)
walkmate_add_module_tests(safety)
walkmate_add_module_tests(body)
walkmate_add_module_tests(intent MODULES body)
walkmate_add_module_tests(perception)
walkmate_add_module_tests(sim)
walkmate_add_module_tests(planning)
walkmate_add_module_tests(follow MODULES scenario)
walkmate_add_module_tests(bench)
walkmate_add_module_tests(controller MODULES body)
walkmate_add_module_tests(session MODULES bench)
# Reliability (issue 10): fault scenarios, stop behaviour, 30-minute sessions, atomic state files.
walkmate_add_test(test_reliability MODULES bench controller
  SOURCES reliability/probe_controller.cpp reliability/run_helpers.cpp reliability/test_faults.cpp
    reliability/test_solver_limit.cpp reliability/test_stop_behaviour.cpp reliability/test_blind_lead.cpp
    reliability/test_atomic_state.cpp reliability/test_long_sessions.cpp reliability/test_late_corridor.cpp
  TIMEOUT 900 LABELS reliability RUN_SERIAL)
# Reproducers of what the fuzzers (fuzz/) found, replayed through the parsers they broke.
file(GLOB regression_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/regressions/*.cpp")
walkmate_add_test(test_regressions MODULES map scenario perception SOURCES ${regression_sources} LABELS regressions)
walkmate_add_test(test_followsim MODULES bench controller
  SOURCES followsim/test_crowd.cpp followsim/test_follow_closed_loop.cpp
  TIMEOUT 900 LABELS follow)
# <- further module test suites go here

# Packaging: install into a scratch prefix, then build a tiny consumer with find_package(walkmate).
add_test(NAME consumer_find_package
  COMMAND ${CMAKE_COMMAND} -DWALKMATE_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_work
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties(consumer_find_package PROPERTIES TIMEOUT 600 LABELS packaging)
add_test(NAME library_exports_public_api_only
  COMMAND ${CMAKE_COMMAND} -DLIBRARY=$<TARGET_FILE:walkmate> -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/check_exports.cmake)
set_tests_properties(library_exports_public_api_only PROPERTIES LABELS packaging)

# The validator CLI over the good and the broken fixtures: exit 0 and 2 as the spec says.
if(TARGET walkmate-bench)
  add_test(NAME bench_validate_good COMMAND walkmate-bench validate ${CMAKE_CURRENT_SOURCE_DIR}/data/scenarios/good)
  add_test(NAME bench_validate_broken COMMAND walkmate-bench validate ${CMAKE_CURRENT_SOURCE_DIR}/data/scenarios/broken)
  set_tests_properties(bench_validate_broken PROPERTIES WILL_FAIL TRUE)
  add_test(NAME bench_validate_reports_every_broken_file
    COMMAND walkmate-bench validate ${CMAKE_CURRENT_SOURCE_DIR}/data/scenarios/broken)
  set_tests_properties(bench_validate_reports_every_broken_file PROPERTIES
    PASS_REGULAR_EXPRESSION "11 scenario file\\(s\\) checked, 11 with errors")
  # test_bench also runs the program itself (shards and merge, bad input beside a good file).
  target_compile_definitions(test_bench PRIVATE WALKMATE_BENCH_EXE="$<TARGET_FILE:walkmate-bench>")
  add_dependencies(test_bench walkmate-bench)
  # scripts/slurm-campaign.sh: its sbatch commands (always), and a small campaign as a real array
  # job on a one-node Slurm started by the test (skipped, saying why, without slurm-wlm or root).
  foreach(mode commands real)
    add_test(NAME bench_slurm_campaign_${mode}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench/slurm_campaign_test.sh ${mode} $<TARGET_FILE:walkmate-bench>
        ${PROJECT_SOURCE_DIR}/scripts/slurm-campaign.sh ${PROJECT_SOURCE_DIR}/maps ${CMAKE_CURRENT_BINARY_DIR}/slurm_${mode})
    set_tests_properties(bench_slurm_campaign_${mode} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 240 LABELS bench)
  endforeach()
endif()

# The repository stands on its own: no tracked file refers to a file outside it.
add_test(NAME repository_no_outside_references
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/repository/no_outside_references.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(repository_no_outside_references PROPERTIES SKIP_RETURN_CODE 77 LABELS repository)

# validate lists every problem of a file, not only its first (tests/data/scenarios/problems).
if(TARGET walkmate-bench)
  add_test(NAME bench_validate_lists_every_problem
    COMMAND walkmate-bench validate ${CMAKE_CURRENT_SOURCE_DIR}/data/scenarios/problems/many_problems.yaml)
  set_tests_properties(bench_validate_lists_every_problem PROPERTIES
    PASS_REGULAR_EXPRESSION "mode = 'asisted'.*route\\[0\\]\\.y = '\\.nan'.*duration = '-3'.*user\\.profile = 'sprinter'.*obstacles\\[0\\]\\.size_y.*seeed: unknown key")
  # generate (issue 19) through the CLI: files the validator accepts; a missing map is exit 2.
  add_test(NAME bench_generate_office COMMAND walkmate-bench generate ${PROJECT_SOURCE_DIR}/maps/walkmate_office.yaml
    --count 12 --seed 3 --twins --out ${CMAKE_CURRENT_BINARY_DIR}/generated_office)
  set_tests_properties(bench_generate_office PROPERTIES FIXTURES_SETUP generated_office
    PASS_REGULAR_EXPRESSION "12 scenario\\(s\\)")
  add_test(NAME bench_generate_office_validates COMMAND walkmate-bench validate ${CMAKE_CURRENT_BINARY_DIR}/generated_office)
  set_tests_properties(bench_generate_office_validates PROPERTIES FIXTURES_REQUIRED generated_office)
  add_test(NAME bench_generate_missing_map COMMAND walkmate-bench generate ${CMAKE_CURRENT_BINARY_DIR}/no_such_map.yaml
    --count 2 --out ${CMAKE_CURRENT_BINARY_DIR}/generated_missing)
  set_tests_properties(bench_generate_missing_map PROPERTIES WILL_FAIL TRUE)
endif()
