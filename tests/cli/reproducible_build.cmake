# The same collection built twice, in two processes, gives the same matching data: every
# vocabulary and word (s2d info's "matching data" checksum). Two processes, because what once
# broke this (FFTW plans chosen by timing) differed only between processes.
foreach(run a b)
  file(REMOVE_RECURSE "${OUT}/${run}.s2db" "${OUT}/${run}.s2db.partial")
  execute_process(COMMAND ${S2D} build ${SOURCE} --out ${OUT}/${run}.s2db --views 24 --vocab 64 --vocab-samples 20000 --backend cpu
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "build ${run} failed (${code}):\n${out}\n${err}")
  endif()
  execute_process(COMMAND ${S2D} info ${OUT}/${run}.s2db RESULT_VARIABLE code OUTPUT_VARIABLE info ERROR_VARIABLE err TIMEOUT 120)
  if(NOT code EQUAL 0 OR NOT info MATCHES "matching data: XXH3 ([0-9a-f]+)")
    message(FATAL_ERROR "s2d info ${run}: no matching-data checksum:\n${info}\n${err}")
  endif()
  set(print_${run} "${CMAKE_MATCH_1}")
  message("${run}: ${CMAKE_MATCH_1}")
endforeach()
if(NOT print_a STREQUAL print_b)
  message(FATAL_ERROR "the same collection built twice gave different matching data: ${print_a} and ${print_b}")
endif()
