# fetrans synth: generates a corpus folder; refuses folders that hold something else.
fetrans_cli_test(NAME synth_tiny ARGS synth --out corpus --preset tiny --threads 2
                 STDERR "wrote 5 takes to corpus in .* s; noise floor [0-9.]+ mm RMS")
fetrans_cli_test(NAME synth_flags_override_preset
                 ARGS synth --out c --preset tiny --sentences 1 --extra-sentences 0 --emotions neutral,angry --format trc --dims 3 --fps 50 --seed 9
                 STDERR "wrote 2 takes to c ")
fetrans_cli_test(NAME synth_2d_csv ARGS synth --out c --preset tiny --dims 2 --format csv
                 STDERR "wrote 5 takes")
fetrans_cli_test(NAME synth_2d_c3d_refused ARGS synth --out c --preset tiny --dims 2 EXIT 2
                 STDERR "fetrans: error: .*dims 2 takes are written as CSV")
fetrans_cli_test(NAME synth_unknown_emotion ARGS synth --out c --emotions neutral,joyful EXIT 2
                 STDERR "fetrans: error: .*unknown emotion 'joyful'")
fetrans_cli_test(NAME synth_bad_preset ARGS synth --out c --preset huge EXIT 2
                 STDERR "fetrans: error: .*preset")
fetrans_cli_test(NAME synth_needs_out ARGS synth --preset tiny EXIT 2 STDERR "fetrans: error: .*--out")
# A folder with files and no corpus.json (here the source tree's tests/cli) is left alone.
fetrans_cli_test(NAME synth_refuses_user_folder ARGS synth --out ${CMAKE_CURRENT_SOURCE_DIR} --preset tiny EXIT 1
                 STDERR "fetrans: error: .*not empty and holds no corpus.json")
