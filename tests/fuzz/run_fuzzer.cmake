# The `fuzz` CTest: seeds from the project's own scenes (huygens-scenegen, .gltf and .glb),
# then FUZZER mutates them for SECONDS into a fresh corpus. Fails on any crash, leak,
# sanitizer report or per-input timeout (libFuzzer exits non-zero and writes the input
# as crash-*/leak-*/timeout-* in WORK_DIR). Its final statistics line gives the
# executions per second and the corpus size (docs/architecture.md "Sanitizers and fuzzing").
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR}/seeds ${WORK_DIR}/corpus)
execute_process(COMMAND ${SCENEGEN} ${WORK_DIR}/seeds --glb RESULT_VARIABLE generated OUTPUT_QUIET)
if(NOT generated EQUAL 0)
  message(FATAL_ERROR "huygens-scenegen could not write the seeds")
endif()
execute_process(
  COMMAND ${FUZZER} -max_total_time=${SECONDS} -timeout=10 -rss_limit_mb=2048 -max_len=1048576
          -print_final_stats=1 -artifact_prefix=${WORK_DIR}/ ${WORK_DIR}/corpus ${WORK_DIR}/seeds
  WORKING_DIRECTORY ${WORK_DIR}
  RESULT_VARIABLE result
  ERROR_VARIABLE log
  OUTPUT_VARIABLE out)
file(WRITE ${WORK_DIR}/fuzzer.log "${out}${log}")
if(NOT result EQUAL 0)
  message(FATAL_ERROR "${log}\nthe scene-loader fuzzer found a problem (exit ${result}); the input is in ${WORK_DIR}")
endif()
# The figures docs/architecture.md quotes: executions per second, corpus entries.
file(GLOB seeds ${WORK_DIR}/seeds/*)
file(GLOB corpus ${WORK_DIR}/corpus/*)
list(LENGTH seeds seedCount)
list(LENGTH corpus corpusCount)
string(REGEX MATCHALL "stat::[a-z_]+: *[0-9]+" stats "${log}")
string(REPLACE ";" ", " stats "${stats}")
file(WRITE ${WORK_DIR}/stats.txt
     "fuzz.scene_loader: ${SECONDS} s, ${seedCount} seeds, ${corpusCount} corpus entries after the run; ${stats}\n")
message(STATUS "fuzz.scene_loader: ${SECONDS} s, ${seedCount} seeds, ${corpusCount} corpus entries; ${stats}")
