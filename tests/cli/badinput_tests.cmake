# The bad-input suite at the command line (issue 9; the readers' cases are in
# tests/unit/io_badinput_test.cpp): a damaged file given to inspect, convert, transfer or train is
# refused with exit 1 (bad file) or 2 (bad argument) and one line naming the file and where.
set(B ${CMAKE_CURRENT_BINARY_DIR}/badinput)
file(WRITE ${B}/empty.c3d "")
file(WRITE ${B}/text.c3d "PathFileType\t4\t(X/Y/Z)\ttext.c3d\n")
file(WRITE ${B}/inf.trc "PathFileType\t4\t(X/Y/Z)\tinf.trc\nDataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\n100\t100\t1\t1\tmm\nFrame#\tTime\tA\t\t\n\t\tX1\tY1\tZ1\n1\t0\t1\tinf\t3\n")
file(WRITE ${B}/garbage.csv "frame,time,A_X,A_Y,A_Z\n0,0,1,2,3\n1,0.01,1,2x,3\n")
file(WRITE ${B}/newer.json "{\"format\": \"fetrans-model\", \"version\": 99}")
file(WRITE ${B}/truncated.json "{\"format\": \"fetrans-model\", \"version\": 1, \"from\": \"neu")
file(WRITE ${B}/corpus/corpus.json "{\"format\": \"fetrans-corpus\", \"version\": 1, \"takes\": [")

fetrans_cli_test(NAME badinput_inspect_empty_c3d ARGS inspect ${B}/empty.c3d EXIT 1
                 STDERR "fetrans: error: [^\n]*empty.c3d: byte 0: file of 0 bytes is shorter than the 512-byte C3D header")
fetrans_cli_test(NAME badinput_inspect_text_as_c3d ARGS inspect ${B}/text.c3d EXIT 1
                 STDERR "fetrans: error: [^\n]*text.c3d: byte [0-9]+: ")
fetrans_cli_test(NAME badinput_convert_infinite_trc_cell ARGS convert ${B}/inf.trc out.csv EXIT 1
                 STDERR "fetrans: error: [^\n]*inf.trc:6: [^\n]*column")
fetrans_cli_test(NAME badinput_convert_garbage_csv_cell ARGS convert ${B}/garbage.csv out.trc EXIT 1
                 STDERR "fetrans: error: [^\n]*garbage.csv:3: [^\n]*2x")
fetrans_cli_test(NAME badinput_inspect_newer_model ARGS inspect ${B}/newer.json EXIT 2
                 STDERR "fetrans: error: [^\n]*newer.json: model format version 99 is newer than this fetrans")
fetrans_cli_test(NAME badinput_transfer_truncated_model ARGS transfer --model ${B}/truncated.json --input x.c3d --out y.c3d
                 EXIT 1 STDERR "fetrans: error: [^\n]*truncated.json: byte [0-9]+: not a JSON model file")
fetrans_cli_test(NAME badinput_train_truncated_manifest ARGS train --corpus ${B}/corpus --out m.json EXIT 1
                 STDERR "fetrans: error: [^\n]*corpus.json")
fetrans_cli_test(NAME badinput_transfer_take_with_other_markers REQUIRES cli_lr_model
                 ARGS transfer --model ${FETRANS_CLI_SHARED}/lr.json --input ${PROJECT_SOURCE_DIR}/data/fixtures/io/fetrans_float.c3d --out out.c3d
                 EXIT 2 STDERR "fetrans: error: [^\n]*fetrans_float.c3d[^\n]*marker")
