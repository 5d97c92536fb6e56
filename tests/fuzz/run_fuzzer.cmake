# One short fuzz run for ctest: FUZZER grows a fresh corpus in WORK/corpus from
# the seeds in SEEDS (which it never writes), with OPTIONS. A finding leaves
# its input as WORK/crash-*, timeout-*, leak-* or oom-* and fails the test.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/corpus)
execute_process(COMMAND ${FUZZER} ${OPTIONS} -artifact_prefix=${WORK}/ ${WORK}/corpus ${SEEDS}
                RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "${FUZZER}: a finding (exit ${code}); the input is in ${WORK}/")
endif()
