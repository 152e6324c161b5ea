# GoogleTest suite of the MD engine (issue 3): collision rule, events, queues, cell grid, energy, overlaps.
add_executable(test_md test_events.cpp test_queue.cpp test_cell_grid.cpp test_pair_filter.cpp test_dynamics.cpp)
target_link_libraries(test_md PRIVATE granular_md GTest::gtest_main)
record_git_commit(test_md engines/common engines/md tests/md CMakeLists.txt cmake)
gtest_discover_tests(test_md)
