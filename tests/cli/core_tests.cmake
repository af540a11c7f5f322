fetrans_cli_test(NAME version ARGS --version STDOUT "^fetrans [0-9]+\\.[0-9]+\\.[0-9]+\n$")
fetrans_cli_test(NAME info_json ARGS info --json STDOUT "^{\"version\":\"[0-9.]+\",\"openmp\":(true|false),\"threads\":[0-9]+")
fetrans_cli_test(NAME no_subcommand EXIT 2 STDERR "fetrans: error: .*subcommand")
fetrans_cli_test(NAME unknown_flag ARGS info --bogus EXIT 2 STDERR "fetrans: error: .*--bogus")
