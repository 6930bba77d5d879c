# Runs `mpsk check DECK`; passes when it exits with code 2 and prints the message the deck's
# first line names (`# expect: REGEX`), or the one in DECK.expect for binary decks.
if(EXISTS "${DECK}.expect")
  file(READ "${DECK}.expect" expect)
else()
  file(STRINGS "${DECK}" first LIMIT_COUNT 1)
  string(REGEX REPLACE "^# expect: " "" expect "${first}")
endif()
string(STRIP "${expect}" expect)
execute_process(COMMAND ${MPSK} check ${DECK} RESULT_VARIABLE code OUTPUT_VARIABLE out
                ERROR_VARIABLE err TIMEOUT 30)
if(NOT code EQUAL 2)
  message(FATAL_ERROR "expected exit code 2, got '${code}'\nstdout: ${out}\nstderr: ${err}")
endif()
if(NOT err MATCHES "${expect}")
  message(FATAL_ERROR "message does not match '${expect}':\n${err}")
endif()
message(STATUS "ok: ${err}")
