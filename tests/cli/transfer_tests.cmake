# Model banks, --emotion, --intensity, --hold-out with --truth, and --json on every subcommand,
# on a tiny corpus with neutral, happy and sad takes of 4 sentences.
set(S ${FETRANS_CLI_SHARED})
set(E ${S}/emotions)
fetrans_cli_test(NAME emotions_corpus SETUP cli_emotions
                 ARGS synth --out ${E} --preset tiny --sentences 4 --extra-sentences 0 --emotions neutral,happy,sad --seed 4 --json
                 JSON "takes=^12$" "folder=emotions$" "noise_floor_mm=^[0-9.]+$")
fetrans_cli_test(NAME train_bank_all SETUP cli_bank REQUIRES cli_emotions
                 ARGS train --corpus ${E} --pair neutral,all --model lr --n-components 6 --hold-out spk0_sen003 --out ${S}/bank.json --force --json
                 JSON "emotions/0=^happy$" "emotions/1=^sad$" "models/0/pairs=^3$" "models/1/to=^sad$" "held_out/0=^spk0_sen003$")
# An emotion without pairs is left out when others train, and said so.
fetrans_cli_test(NAME train_bank_skips_an_emotion_without_pairs REQUIRES cli_emotions
                 ARGS train --corpus ${E} --pair neutral,happy,angry --model lr --n-components 6 --out partial.json --json
                 STDERR "no model for angry: prepare_pairs: .*wrote the model bank partial.json \\(lr models to \\[\"happy\"\\]\\); not trained"
                 JSON "emotions/0=^happy$" "not_trained/angry=no \\(neutral, angry\\) pairs")
fetrans_cli_test(NAME train_bank_with_no_usable_emotion REQUIRES cli_emotions
                 ARGS train --corpus ${E} --pair neutral,angry,fear --model lr --out none.json EXIT 2
                 STDERR "no emotion had usable \\(neutral, emotion\\) pairs; nothing was written")
fetrans_cli_test(NAME train_pair_repeated ARGS train --pair neutral,happy,happy EXIT 2
                 STDERR "--pair: 'happy' is listed twice or is FROM")
fetrans_cli_test(NAME train_hold_out_unknown REQUIRES cli_emotions
                 ARGS train --corpus ${E} --model lr --hold-out spk7_sen000 --out m.json EXIT 2
                 STDERR "hold-out: the corpus in '[^']*' has no take 'spk7_sen000'")
fetrans_cli_test(NAME inspect_bank REQUIRES cli_bank ARGS inspect ${S}/bank.json --json
                 JSON "kind=^model_bank$" "emotions/1=^sad$" "models/0/pair/1=^happy$" "models/1/metadata/held_out/0=^spk0_sen003$")
fetrans_cli_test(NAME inspect_bank_text REQUIRES cli_bank ARGS inspect ${S}/bank.json
                 STDOUT "^model bank: [^\n]*bank.json \\([0-9]+ bytes\\), 2 models from neutral\n\n\\[happy\\]\nkind: model\n")
fetrans_cli_test(NAME transfer_bank_needs_emotion REQUIRES "cli_emotions;cli_bank"
                 ARGS transfer --model ${S}/bank.json --input ${E}/spk0_sen003_neutral.c3d --out o.c3d EXIT 2
                 STDERR "--emotion: [^\n]*bank.json: the model bank has 2 models; name one with --emotion \\(it has: happy, sad\\)")
fetrans_cli_test(NAME transfer_bank_unknown_emotion REQUIRES "cli_emotions;cli_bank"
                 ARGS transfer --model ${S}/bank.json --emotion angry --input ${E}/spk0_sen003_neutral.c3d --out o.c3d --json EXIT 2
                 STDERR "no model to 'angry' \\(it has: happy, sad\\)"
                 JSON "error/exit_code=^2$" "error/message=no model to 'angry'")
# The main job's honest check: a held-out neutral take against its true emotional take.
fetrans_cli_test(NAME transfer_held_out_against_truth REQUIRES "cli_emotions;cli_bank"
                 ARGS transfer --model ${S}/bank.json --emotion sad --input ${E}/spk0_sen003_neutral.c3d --out sad.trc
                      --truth ${E}/spk0_sen003_sad.c3d --labels ${E}/spk0_sen003_neutral.TextGrid --truth-labels ${E}/spk0_sen003_sad.TextGrid
                 STDOUT "^RMS marker error against the truth [^\n]*spk0_sen003_sad.c3d: [0-9]+\\.[0-9][0-9][0-9] mm over [0-9]+ frames \\(the neutral input: [0-9]+\\.[0-9][0-9][0-9] mm\\) \\(both head-fixed; truth aligned by labels; intensity 1\\)\n$")
fetrans_cli_test(NAME transfer_truth_json_dtw REQUIRES "cli_emotions;cli_bank"
                 ARGS transfer --model ${S}/bank.json --emotion happy --input ${E}/spk0_sen003_neutral.c3d --out happy.c3d
                      --truth ${E}/spk0_sen003_happy.c3d --intensity 0.5 --json
                 JSON "to=^happy$" "intensity=^0.5$" "takes/0/rms_error_mm=^[0-9.]+(e-?[0-9]+)?$" "takes/0/input_rms_error_mm=^[0-9.]+" "takes/0/truth_alignment=^dtw \\(no labels for both takes\\)$" "failed=^0$")
fetrans_cli_test(NAME transfer_truth_needs_one_input REQUIRES "cli_emotions;cli_bank"
                 ARGS transfer --model ${S}/bank.json --emotion sad --input ${E}/spk0_sen002_neutral.c3d ${E}/spk0_sen003_neutral.c3d
                      --out-dir out --truth ${E}/spk0_sen003_sad.c3d EXIT 2 STDERR "--truth: compares one input with its truth, but 2 inputs")
fetrans_cli_test(NAME transfer_labels_without_truth REQUIRES "cli_emotions;cli_bank"
                 ARGS transfer --model ${S}/bank.json --emotion sad --input ${E}/spk0_sen003_neutral.c3d --out o.c3d
                      --labels ${E}/spk0_sen003_neutral.TextGrid EXIT 2 STDERR "--labels: only used to align --truth")
fetrans_cli_test(NAME transfer_intensity_out_of_range REQUIRES "cli_emotions;cli_bank"
                 ARGS transfer --model ${S}/bank.json --emotion sad --input ${E}/spk0_sen003_neutral.c3d --out o.c3d --intensity 2.5
                 EXIT 2 STDERR "--intensity: TransferOptions: intensity \\(2.5\\) is above its maximum 2")
fetrans_cli_test(NAME transfer_help_lists_intensity ARGS transfer --help
                 STDOUT "--intensity FLOAT +scale of the emotional change[^\n]*\\[default: 1; \\[0, 2\\]\\]")
# --json on the remaining subcommands: one document on stdout, errors as {"error": ...}.
fetrans_cli_test(NAME info_json_parses ARGS info --json JSON "version=^[0-9]+\\.[0-9]+\\.[0-9]+$" "openmp=^O[NF]F?$")
fetrans_cli_test(NAME convert_json REQUIRES cli_emotions ARGS convert ${E}/spk0_sen000_sad.c3d sad.trc --json
                 JSON "output=^sad.trc$" "markers=^103$" "fps=^100")
fetrans_cli_test(NAME inspect_take_json REQUIRES cli_emotions ARGS inspect ${E}/spk0_sen000_sad.c3d --json
                 JSON "kind=^take$" "markers=^103$")
fetrans_cli_test(NAME evaluate_json REQUIRES cli_emotions
                 ARGS evaluate --corpus ${E} --models lr,copy_input --splits 1 --test-size 1 --n-components 6 --noise-levels 1 --noise-targets input --json
                 JSON "pairs=^4$" "pair/1=^happy$")
fetrans_cli_test(NAME bad_flag_json_error ARGS train --epochs 0 --json EXIT 2
                 JSON "error/exit_code=^2$" "error/message=^--epochs: CdParams: epochs \\(0\\) is below its minimum 1$")
fetrans_cli_test(NAME missing_input_json_error ARGS inspect /no/such/take.c3d --json EXIT 1
                 JSON "error/exit_code=^1$" "error/message=/no/such/take.c3d")

# Scenarios of several commands (cmake -P scripts): the same training twice gives the same
# bytes; a stopped training resumes to the same bytes; Ctrl-C keeps the checkpoint and exits 130;
# a hand-edited model is refused.
foreach(scenario determinism resume sigint checksum)
  add_test(NAME cli.scenario_${scenario}
           COMMAND "${CMAKE_COMMAND}" "-DEXE=$<TARGET_FILE:fetrans_cli>" "-DCORPUS=${E}"
                   "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/scenario_${scenario}"
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/scenario_${scenario}.cmake")
  set_tests_properties(cli.scenario_${scenario} PROPERTIES FIXTURES_REQUIRED cli_emotions TIMEOUT 120)
endforeach()
# --quiet: nothing on stderr but errors (here none: the default corpus line, the pairs and the
# progress are all left out).
fetrans_cli_test(NAME train_quiet REQUIRES cli_emotions
                 ARGS train --corpus ${E} --epochs 2 --gibbs-steps 2 --hidden-units 4 --n-components 6 --out q.json --quiet
                 STDERR "^$")
fetrans_cli_test(NAME transfer_quiet_json REQUIRES "cli_emotions;cli_bank"
                 ARGS transfer --model ${S}/bank.json --emotion sad --input ${E}/spk0_sen003_neutral.c3d --out q.c3d --quiet --json
                 STDERR "^$" JSON "takes/0/frames=^[0-9]+$")
