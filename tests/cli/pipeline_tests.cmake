# train / transfer / evaluate / inspect / convert on a tiny generated corpus.
set(S ${FETRANS_CLI_SHARED})
fetrans_cli_test(NAME pipeline_corpus SETUP cli_corpus
                 ARGS synth --out ${S}/corpus --preset tiny --sentences 6 --extra-sentences 0 --seed 3
                 STDERR "wrote 12 takes")
fetrans_cli_test(NAME train_lr SETUP cli_lr_model REQUIRES cli_corpus
                 ARGS train --corpus ${S}/corpus --model lr --n-components 8 --out ${S}/lr.json --force --json
                 STDOUT "\"kind\":\"lr\",\"from\":\"neutral\",\"to\":\"happy\",\"pairs\":6,")
fetrans_cli_test(NAME train_iotrbm REQUIRES cli_corpus
                 ARGS train --corpus ${S}/corpus --epochs 3 --gibbs-steps 5 --n-components 8 --out iotrbm.json
                 STDERR "epoch 3/3 .*wrote iotrbm.json \\(iotrbm, 6 pairs")
fetrans_cli_test(NAME train_bad_flag_value ARGS train --epochs 0 EXIT 2
                 STDERR "fetrans: error: --epochs: CdParams: epochs \\(0\\) is below its minimum 1")
fetrans_cli_test(NAME train_unknown_flag ARGS train --epoch 3 EXIT 2 STDERR "fetrans: error: .*--epoch")
fetrans_cli_test(NAME train_bad_pair ARGS train --pair neutral EXIT 2
                 STDERR "--pair: expected FROM,TO \\(e.g. neutral,happy\\), a list neutral,happy,sad or neutral,all, got 'neutral'")
fetrans_cli_test(NAME train_missing_corpus ARGS train --corpus /no/such/corpus --out m.json EXIT 1
                 STDERR "fetrans: error: .*/no/such/corpus")
# --help lists every parameter with its default and range.
fetrans_cli_test(NAME train_help ARGS train --help
                 STDOUT "--config FILE.json.*--hidden-units INT +hidden units Nh \\[default: 10; \\[1, 100000\\]\\].*--learning-rate FLOAT.*--cv-folds INT.*--mlp-iterations INT.*--n-components INT")
# A config file and a flag: the flag wins, the rest comes from the file.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/config.json "{\"cv_folds\": 0, \"ridge_lambda\": 3.5, \"n_components\": 6}")
fetrans_cli_test(NAME train_config_and_flag SETUP cli_config_model REQUIRES cli_corpus
                 ARGS train --corpus ${S}/corpus --model lr --config ${CMAKE_CURRENT_BINARY_DIR}/config.json --n-components 7 --out ${S}/config.json --force)
fetrans_cli_test(NAME train_config_effective REQUIRES cli_config_model
                 ARGS inspect ${S}/config.json --json
                 STDOUT "\"input_features\":7,\"output_features\":7,.*\"n_components\":7,.*\"ridge_lambda\":3.5")
fetrans_cli_test(NAME transfer_one REQUIRES "cli_corpus;cli_lr_model"
                 ARGS transfer --model ${S}/lr.json --input ${S}/corpus/spk0_sen000_neutral.c3d --out happy.trc
                 STDERR "spk0_sen000_neutral.c3d -> happy.trc \\([0-9]+ frames, neutral -> happy\\)")
fetrans_cli_test(NAME transfer_missing_input REQUIRES cli_lr_model
                 ARGS transfer --model ${S}/lr.json --input /no/such/take.c3d --out out.c3d EXIT 1
                 STDERR "fetrans: error: /no/such/take.c3d")
fetrans_cli_test(NAME transfer_never_overwrites_the_input REQUIRES "cli_corpus;cli_lr_model"
                 ARGS transfer --model ${S}/lr.json --input ${S}/corpus/spk0_sen000_neutral.c3d --out ${S}/corpus/spk0_sen000_neutral.c3d --force
                 EXIT 2 STDERR "is one of the inputs; refusing to overwrite it")
fetrans_cli_test(NAME transfer_corrupt_model ARGS transfer --model ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt --input x.c3d --out y.c3d
                 EXIT 1 STDERR "fetrans: error: .*CMakeLists.txt: byte [0-9]+: not a JSON model file")
fetrans_cli_test(NAME evaluate_tiny REQUIRES cli_corpus
                 ARGS evaluate --corpus ${S}/corpus --models lr,ar,copy_input,zero_velocity --splits 2 --test-size 2 --n-components 8 --noise-levels 1 --noise-targets input
                 STDOUT "## Table I: RMS marker error \\(mm\\), neutral -> happy, 6 pairs.*\\| lr \\| [0-9.]+ \\| [0-9.]+ \\| [0-9.]+ ± [0-9.]+ \\|.*## Table II.*\\| zero_velocity \\| [0-9.]+ ± [0-9.]+ \\| [0-9.]+ ± [0-9.]+ \\|")
fetrans_cli_test(NAME evaluate_unknown_model ARGS evaluate --models lr,svm EXIT 2
                 STDERR "unknown model 'svm' \\(known: iotrbm, lr, ar, mlp, copy_input, zero_velocity\\)")
fetrans_cli_test(NAME inspect_corpus REQUIRES cli_corpus ARGS inspect ${S}/corpus --json
                 STDOUT "\"kind\":\"corpus\",.*\"takes\":12,.*\"pairs_with_neutral\":{\"happy\":6}")
fetrans_cli_test(NAME inspect_take REQUIRES cli_corpus ARGS inspect ${S}/corpus/spk0_sen001_happy.c3d
                 STDOUT "markers: 103\ndims: 3\nframes: [0-9]+\nfps: 100")
fetrans_cli_test(NAME convert_c3d_to_csv REQUIRES cli_corpus
                 ARGS convert ${S}/corpus/spk0_sen001_happy.c3d take.csv
                 STDERR "-> take.csv \\(103 markers, [0-9]+ frames\\)")
fetrans_cli_test(NAME transfer_refuses_two_inputs_onto_one_output REQUIRES "cli_corpus;cli_lr_model"
                 ARGS transfer --model ${S}/lr.json --input ${S}/corpus/spk0_sen000_neutral.c3d ${S}/corpus/spk0_sen000_neutral.c3d --out-dir out
                 EXIT 2 STDERR "two inputs would both be written to 'out/spk0_sen000_neutral_happy.c3d'")
