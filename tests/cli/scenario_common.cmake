# Helpers of the scenario scripts (run with -DEXE=fetrans -DCORPUS=dir -DWORK_DIR=dir).
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

# fetrans(EXIT code ARGS ...): runs fetrans in WORK_DIR, fails unless it exits with `code`;
# its stdout and stderr are left in FETRANS_STDOUT and FETRANS_STDERR.
function(fetrans)
  cmake_parse_arguments(F "" "EXIT" "ARGS" ${ARGN})
  execute_process(COMMAND "${EXE}" ${F_ARGS} WORKING_DIRECTORY "${WORK_DIR}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc STREQUAL F_EXIT)
    message(FATAL_ERROR "expected exit ${F_EXIT}, got ${rc}: fetrans ${F_ARGS}\nstdout:\n${out}\nstderr:\n${err}")
  endif()
  set(FETRANS_STDOUT "${out}" PARENT_SCOPE)
  set(FETRANS_STDERR "${err}" PARENT_SCOPE)
endfunction()

function(expect_same_bytes a b)
  file(SHA256 "${WORK_DIR}/${a}" ha)
  file(SHA256 "${WORK_DIR}/${b}" hb)
  if(NOT ha STREQUAL hb)
    message(FATAL_ERROR "${a} and ${b} differ")
  endif()
endfunction()

function(expect_exists path yes)
  if(yes AND NOT EXISTS "${WORK_DIR}/${path}")
    message(FATAL_ERROR "${path} is missing")
  elseif(NOT yes AND EXISTS "${WORK_DIR}/${path}")
    message(FATAL_ERROR "${path} exists but should not")
  endif()
endfunction()

# A short IOTRBM training of the corpus's neutral/happy pairs.
set(TRAIN train --corpus ${CORPUS} --epochs 6 --gibbs-steps 3 --hidden-units 4 --n-components 6 --patience 0 --seed 7)
