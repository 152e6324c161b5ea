# Tests of the continuum engine granular-continuum (SPEC section 4).
add_executable(test_continuum test_riemann.cpp test_convergence.cpp test_cooling.cpp test_piston.cpp
               test_perturbation.cpp test_diffusion.cpp)
target_link_libraries(test_continuum PRIVATE granular_continuum_core GTest::gtest_main)
record_git_commit(test_continuum engines/common engines/continuum tests/continuum CMakeLists.txt cmake)
gtest_discover_tests(test_continuum)
