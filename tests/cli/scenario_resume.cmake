# A training stopped after epoch 3 (as Ctrl-C would: exit 130, no model file, the epoch-2
# checkpoint kept) and resumed writes the same bytes as the uninterrupted run.
include("${CMAKE_CURRENT_LIST_DIR}/scenario_common.cmake")
fetrans(EXIT 0 ARGS ${TRAIN} --out whole.json)
fetrans(EXIT 130 ARGS ${TRAIN} --out run.json --checkpoint-every 2 --stop-after-epoch 3)
if(NOT FETRANS_STDERR MATCHES "run.json was not written; the last checkpoint \\(epoch 2\\) is run.checkpoint.json: continue with fetrans train --resume run.checkpoint.json")
  message(FATAL_ERROR "unexpected message:\n${FETRANS_STDERR}")
endif()
expect_exists(run.json NO)
expect_exists(run.checkpoint.json YES)
# The checkpoint sets the corpus and the parameters: the same flags again are refused.
fetrans(EXIT 2 ARGS train --resume run.checkpoint.json --corpus ${CORPUS} --out run.json)
fetrans(EXIT 0 ARGS train --resume run.checkpoint.json --out run.json)
if(NOT FETRANS_STDERR MATCHES "resuming run.checkpoint.json after epoch 2.*epoch 3/6")
  message(FATAL_ERROR "unexpected message:\n${FETRANS_STDERR}")
endif()
expect_same_bytes(whole.json run.json)
expect_exists(run.checkpoint.json NO)  # removed once the model is written
