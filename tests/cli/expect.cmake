# Runs COMMAND; passes when its exit code is EXPECT_EXIT and its output matches EXPECT_REGEX.
# A command that hangs fails after 120 s, or the test's own $S2D_TEST_HANG_LIMIT (a long test),
# or $S2D_TEST_TIMEOUT where that is longer (sanitizer builds run slower).
set(timeout 120)
if(DEFINED ENV{S2D_TEST_HANG_LIMIT})
  set(timeout $ENV{S2D_TEST_HANG_LIMIT})
endif()
if(DEFINED ENV{S2D_TEST_TIMEOUT} AND $ENV{S2D_TEST_TIMEOUT} GREATER timeout)
  set(timeout $ENV{S2D_TEST_TIMEOUT})
endif()
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT ${timeout})
message("exit ${code}\n--- stdout\n${out}--- stderr\n${err}")
if(NOT "${code}" STREQUAL "${EXPECT_EXIT}")
  message(FATAL_ERROR "expected exit code ${EXPECT_EXIT}, got ${code}")
endif()
if(NOT "${out}${err}" MATCHES "${EXPECT_REGEX}")
  message(FATAL_ERROR "output does not match '${EXPECT_REGEX}'")
endif()
