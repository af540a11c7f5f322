# A real SIGINT during training: it stops after the current minibatch, keeps the last checkpoint,
# writes no model file and exits 130. Needs a POSIX shell to send the signal.
include("${CMAKE_CURRENT_LIST_DIR}/scenario_common.cmake")
find_program(SH sh)
if(NOT SH)
  message(STATUS "no sh: skipped")
  return()
endif()
# Enough epochs that training is still running when the first checkpoint appears.
string(REPLACE ";" " " train "${TRAIN}")
string(REPLACE "--epochs 6" "--epochs 1000000" train "${train}")
execute_process(
  COMMAND "${SH}" -c "'${EXE}' ${train} --out m.json --checkpoint-every 1 2>err.txt & pid=$!
    while [ ! -f m.checkpoint.json ]; do sleep 0.05; done
    kill -INT $pid; wait $pid; echo $?"
  WORKING_DIRECTORY "${WORK_DIR}" OUTPUT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE TIMEOUT 100)
file(READ "${WORK_DIR}/err.txt" err)
if(NOT rc STREQUAL "130" OR NOT err MATCHES "training stopped by SIGINT \\(Ctrl-C\\); m.json was not written; the last checkpoint")
  message(FATAL_ERROR "expected exit 130 and the message, got ${rc}:\n${err}")
endif()
expect_exists(m.json NO)
expect_exists(m.checkpoint.json YES)
