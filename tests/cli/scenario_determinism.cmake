# The same fetrans train command with the same seed writes the same model file bytes twice
# (an IOTRBM, whose training draws random numbers on 2 threads).
include("${CMAKE_CURRENT_LIST_DIR}/scenario_common.cmake")
fetrans(EXIT 0 ARGS ${TRAIN} --threads 2 --out a.json)
fetrans(EXIT 0 ARGS ${TRAIN} --threads 2 --out b.json)
expect_same_bytes(a.json b.json)
