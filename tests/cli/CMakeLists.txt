slidelab_add_test(cli_test cli_test.cc)
add_dependencies(cli_test slidelab)
