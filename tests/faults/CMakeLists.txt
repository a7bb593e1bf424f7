# The writers under fault injection: write_faults is an LD_PRELOAD shim (built only for the tests)
# that fails the N-th write/fsync/ftruncate/rename of a process or kills it there.
add_library(write_faults SHARED write_faults.cc)
target_link_libraries(write_faults PRIVATE ${CMAKE_DL_LIBS})
slidelab_add_test(writer_faults_test writer_faults_test.cc)
target_compile_definitions(writer_faults_test PRIVATE WRITE_FAULTS_LIBRARY="$<TARGET_FILE:write_faults>")
add_dependencies(writer_faults_test slidelab write_faults)
