add_executable(test_common test_closures.cpp test_cli.cpp test_h5file.cpp)
target_link_libraries(test_common PRIVATE granular_common GTest::gtest_main)
record_git_commit(test_common engines/common tests/common CMakeLists.txt cmake)
gtest_discover_tests(test_common)

# Writes a small labelled file, read back by tests/python/test_h5file.py through xarray.
add_executable(h5-sample write_sample.cpp)
target_link_libraries(h5-sample PRIVATE granular_common)
record_git_commit(h5-sample engines/common tests/common CMakeLists.txt cmake)
