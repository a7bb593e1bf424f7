# The agreement suite runs the slidelab binary on scenarios/agreement/*.yaml (docs/compare.md).
slidelab_add_test(agreement_suite_test agreement_suite_test.cc)
add_dependencies(agreement_suite_test slidelab)
