# A run that fails after it started (here: loads.csv cannot be created because a folder of that
# name is in the way) must stop with a message and leave case.resolved.yaml, the log and a
# summary.json whose status is failed and that says why.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT}/loads.csv)
execute_process(COMMAND ${RW} run ${CASE} --backend cpu --out ${OUT}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "the run succeeded; expected it to stop")
endif()
foreach(f case.resolved.yaml summary.json rotorwake.log)
  if(NOT EXISTS ${OUT}/${f})
    message(FATAL_ERROR "${f} missing after a failed run")
  endif()
endforeach()
file(READ ${OUT}/summary.json summary)
string(JSON status GET "${summary}" status)
string(JSON error GET "${summary}" error)
if(NOT status STREQUAL "failed" OR NOT error MATCHES "loads.csv")
  message(FATAL_ERROR "summary.json: status '${status}', error '${error}'")
endif()
