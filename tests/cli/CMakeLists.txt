slidelab_add_test(cli_test cli_test.cc)
add_dependencies(cli_test slidelab)
slidelab_add_test(validate_test validate_test.cc)
add_dependencies(validate_test slidelab)
