# Continuum engine granular-continuum (SPEC section 4): the solver as a library (used by the tests)
# and the command-line program.
add_library(granular_continuum_core STATIC simulation.cpp bvals/boundaries.cpp diffusion/viscous_flux.cpp
            diffusion/rkl2.cpp)
target_include_directories(granular_continuum_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# OpenMP threads over the grid (parallel.hpp): the results do not depend on the thread count.
find_package(OpenMP REQUIRED COMPONENTS CXX)
target_link_libraries(granular_continuum_core PUBLIC granular_common OpenMP::OpenMP_CXX)

add_executable(granular-continuum main.cpp flags.cpp problems/piston.cpp problems/riemann.cpp outputs/profiles.cpp)
target_link_libraries(granular-continuum PRIVATE granular_continuum_core granular_common)
record_git_commit(granular-continuum engines/common engines/continuum CMakeLists.txt cmake)
