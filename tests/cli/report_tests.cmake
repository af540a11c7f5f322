# fetrans report and evaluate --report on the tiny generated corpus (pipeline_tests.cmake makes
# it and the LR model), then the pages checked by tests/browser/check_report.py: their structure
# always, their rendering in headless Chromium where one is installed (skipped otherwise).
set(S ${FETRANS_CLI_SHARED})
set(C ${S}/corpus/spk0_sen000)
fetrans_cli_test(NAME report_transfer SETUP cli_report_html REQUIRES "cli_corpus;cli_lr_model"
                 ARGS report --model ${S}/lr.json --input ${C}_neutral.c3d --labels ${C}_neutral.TextGrid
                      --truth ${C}_happy.c3d --truth-labels ${C}_happy.TextGrid --out ${S}/report.html --force
                 STDERR "wrote .*/report.html \\([0-9]+ frames, neutral -> happy, truth aligned by labels, RMS error [0-9.]+ mm\\)")
fetrans_cli_test(NAME report_truth_by_dtw REQUIRES "cli_corpus;cli_lr_model"
                 ARGS report --model ${S}/lr.json --input ${C}_neutral.c3d --truth ${C}_happy.c3d --out report.html
                 STDERR "wrote report.html \\([0-9]+ frames, neutral -> happy, truth aligned by dtw \\(no labels for both takes\\), RMS error [0-9.]+ mm\\)")
fetrans_cli_test(NAME report_without_truth REQUIRES "cli_corpus;cli_lr_model"
                 ARGS report --model ${S}/lr.json --input ${C}_neutral.c3d --out report.html
                 STDERR "wrote report.html \\([0-9]+ frames, neutral -> happy\\)\n$")
fetrans_cli_test(NAME report_json REQUIRES "cli_corpus;cli_lr_model"
                 ARGS report --model ${S}/lr.json --input ${C}_neutral.c3d --truth ${C}_happy.c3d --out report.html --json
                 STDOUT "^{\"report\":\"report.html\",.*\"frames\":[0-9]+,\"from\":\"neutral\",\"to\":\"happy\",.*\"truth_alignment\":\"dtw \\(no labels for both takes\\)\",\"rms_error_mm\":[0-9.]+}\n$")
fetrans_cli_test(NAME report_refuses_to_overwrite REQUIRES "cli_corpus;cli_lr_model;cli_report_html"
                 ARGS report --model ${S}/lr.json --input ${C}_neutral.c3d --out ${S}/report.html
                 EXIT 2 STDERR "fetrans: error: --out: '.*/report.html' exists; refusing to overwrite it \\(use --force\\)")
fetrans_cli_test(NAME report_never_overwrites_an_input REQUIRES "cli_corpus;cli_lr_model"
                 ARGS report --model ${S}/lr.json --input ${C}_neutral.c3d --out ${S}/lr.json --force
                 EXIT 2 STDERR "--out: '.*/lr.json' is one of the inputs; refusing to overwrite it")
fetrans_cli_test(NAME report_missing_model ARGS report --model /no/such/model.json --input x.c3d --out r.html
                 EXIT 1 STDERR "fetrans: error: .*/no/such/model.json")
fetrans_cli_test(NAME report_intensity REQUIRES "cli_corpus;cli_lr_model"
                 ARGS report --model ${S}/lr.json --input ${C}_neutral.c3d --intensity 0 --out report.html
                 STDERR "wrote report.html")
fetrans_cli_test(NAME report_refuses_head_motion ARGS report --model m.json --input x.c3d --keep-head-motion --out r.html
                 EXIT 2 STDERR "fetrans: error: --keep-head-motion: the report shows the clips head-fixed")
fetrans_cli_test(NAME report_needs_out ARGS report --model m.json --input x.c3d
                 EXIT 2 STDERR "fetrans: error: --out is required")
fetrans_cli_test(NAME report_truth_labels_need_truth ARGS report --model m.json --input x.c3d --truth-labels x.TextGrid --out r.html
                 EXIT 2 STDERR "fetrans: error: --truth-labels: given without --truth")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/too_long.lab "0.0 0.5 HH\n0.5 99.0 AY\n")
fetrans_cli_test(NAME report_labels_longer_than_the_take REQUIRES "cli_corpus;cli_lr_model"
                 ARGS report --model ${S}/lr.json --input ${C}_neutral.c3d --labels ${CMAKE_CURRENT_BINARY_DIR}/too_long.lab --out r.html
                 EXIT 1 STDERR "fetrans: error: .*too_long.lab: labels end at 99 s, after the motion's [0-9.]+ s")
fetrans_cli_test(NAME evaluate_report SETUP cli_eval_report_html REQUIRES cli_corpus
                 ARGS evaluate --corpus ${S}/corpus --models lr,copy_input --splits 2 --test-size 2 --n-components 8
                      --noise-levels 1 --noise-targets input --report ${S}/evaluation.html --force
                 STDOUT "## Table I")

find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  set(check ${PROJECT_SOURCE_DIR}/tests/browser/check_report.py)
  foreach(kind transfer evaluation)
    set(page ${S}/report.html)
    set(fixture cli_report_html)
    if(kind STREQUAL "evaluation")
      set(page ${S}/evaluation.html)
      set(fixture cli_eval_report_html)
    endif()
    add_test(NAME report.${kind}_structure COMMAND ${Python3_EXECUTABLE} ${check} --kind ${kind} --no-browser ${page})
    add_test(NAME browser.${kind}_report
             COMMAND ${Python3_EXECUTABLE} ${check} --kind ${kind} --screenshot ${S}/${kind}_report.png ${page})
    set_tests_properties(report.${kind}_structure browser.${kind}_report PROPERTIES FIXTURES_REQUIRED ${fixture})
    set_tests_properties(browser.${kind}_report PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL ON)
  endforeach()
else()
  message(STATUS "fetrans: no Python 3 interpreter; the checks of the HTML reports are not added")
endif()
