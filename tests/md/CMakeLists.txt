# GoogleTest suite of the MD engine: collision rule, events, queues, cell grid, energy, overlaps.
add_executable(test_md test_events.cpp test_queue.cpp test_cell_grid.cpp test_pair_filter.cpp test_dynamics.cpp
               test_modes.cpp)
target_link_libraries(test_md PRIVATE granular_md GTest::gtest_main)
record_git_commit(test_md engines/common engines/md tests/md CMakeLists.txt cmake)
gtest_discover_tests(test_md)

# The memory guard counts every output array: a run whose profiles and diagnostics alone would need
# 84.8 GiB (13 strips, 140 bytes each, at 5·10^7 output times) is refused before any work with the input-error exit
# (2) and one line naming --dt-out, instead of dying of an allocation failure.
add_test(NAME md_memory_guard_counts_every_output
         COMMAND granular-md --n 500 --ly 2 --dx 2 --t-therm 1 --t-end 0.5 --dt-out 1e-8 --out ${CMAKE_CURRENT_BINARY_DIR}/guard.h5)
set_tests_properties(md_memory_guard_counts_every_output PROPERTIES
  PASS_REGULAR_EXPRESSION "^granular-md: error: --dt-out: the outputs would need [0-9]+ GiB \\(profiles 84\\.8, "
  TIMEOUT 20)
