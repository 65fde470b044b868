# CLI test of `walkmate-bench run` exit codes (spec): 0 all ran and met their expect, 1 one
# missed it, 2 one could not run (results.json still written, with `error` set).
#   cmake -DBENCH=<walkmate-bench> -DSUITE=<maps/scenarios> -DWORK=<scratch dir> -P cli_exit_codes.cmake
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
file(WRITE "${WORK}/broken.yaml" "version: 1\nname: broken\nmap: missing.yaml\nstart: {x: 0, y: 0, yaw: 0}\nmode: assisted\nroute: [{x: 1, y: 0}]\n")

function(expect_exit code)
  execute_process(COMMAND "${BENCH}" run ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL code)
    message(FATAL_ERROR "walkmate-bench run ${ARGN}: exit ${rc}, expected ${code}\n${out}\n${err}")
  endif()
endfunction()

expect_exit(0 "${SUITE}/care_home_corridor_straight.yaml" --controller non_assisted --out "${WORK}/ok")
expect_exit(1 "${SUITE}/care_home_chair.yaml" --controller non_assisted --out "${WORK}/missed")
expect_exit(2 "${WORK}/broken.yaml" "${SUITE}/care_home_corridor_straight.yaml" --controller non_assisted --out "${WORK}/broken")
file(READ "${WORK}/broken/results.json" json)
string(JSON n LENGTH "${json}" scenarios)
string(JSON err GET "${json}" scenarios 0 error)
string(JSON ok GET "${json}" scenarios 1 success)
if(NOT n EQUAL 2 OR err STREQUAL "" OR NOT ok)
  message(FATAL_ERROR "results.json: ${n} rows, first error '${err}', second success ${ok}")
endif()
