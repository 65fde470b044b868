# The robot's library exports walkmate's public API only: no simulator, benchmark, test oracle or
# internal (*_detail, detail, yaml, svg) symbols, and none of its dependencies' (FCL, OctoMap, OMPL).
execute_process(COMMAND nm -DC --defined-only ${LIBRARY} OUTPUT_VARIABLE symbols RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "nm -DC ${LIBRARY} failed: ${rc}")
endif()
string(REGEX MATCHALL "[^\n]*(walkmate::(sim|bench|svg|yaml)::|_detail::|::detail::|::Impl::|Reference| fcl::| octomap::| ompl::)[^\n]*"
  leaked "${symbols}")
if(leaked)
  list(LENGTH leaked count)
  list(SUBLIST leaked 0 10 first)
  string(REPLACE ";" "\n" first "${first}")
  message(FATAL_ERROR "${LIBRARY} exports ${count} symbols it should hide, e.g.:\n${first}")
endif()
string(REGEX MATCHALL "walkmate::SharedController::step" public "${symbols}")
if(NOT public)
  message(FATAL_ERROR "${LIBRARY} does not export walkmate::SharedController::step")
endif()
