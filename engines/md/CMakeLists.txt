# The event-driven MD engine granular-md (SPEC sections 1, 3, 7): its roles as a library (used by
# the tests and benchmark tools; the header-only folders dynamics/, boundaries/, queues/, scans/,
# support/ with it) and the program (main.cpp and run/: flags, one run, output).
add_library(granular_md STATIC scheduler/simulation.cpp setup/setup.cpp sampling/sampler.cpp cells/cell_size.cpp)
target_include_directories(granular_md PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(granular_md PUBLIC granular_common)

add_executable(granular-md main.cpp run/flags.cpp run/piston_run.cpp)
target_link_libraries(granular-md PRIVATE granular_md)
record_git_commit(granular-md engines/common engines/md CMakeLists.txt cmake)

# The pair scans use 8- and 4-wide vectors: AVX2 (x86-64-v3) when the build machine has it, else the
# baseline ISA. No contraction into FMA, so that the results are bit for bit the same either way.
include(CheckCXXSourceRuns)
set(CMAKE_REQUIRED_FLAGS -march=x86-64-v3)
check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\") ? 0 : 1; }" GRANULAR_MD_HAVE_AVX2)
unset(CMAKE_REQUIRED_FLAGS)
set(GRANULAR_MD_ARCH "$<$<BOOL:${GRANULAR_MD_HAVE_AVX2}>:-march=x86-64-v3>" CACHE STRING "ISA flags of the MD engine")
target_compile_options(granular_md PRIVATE ${GRANULAR_MD_ARCH} -ffp-contract=off)

# Benchmark tool (benchmarks/md): cost of the event loop against the cell size within one run.
add_executable(md-cell-size-scan ${CMAKE_SOURCE_DIR}/benchmarks/md/cell_size_scan.cpp)
target_link_libraries(md-cell-size-scan PRIVATE granular_md)
record_git_commit(md-cell-size-scan engines/common engines/md benchmarks/md CMakeLists.txt cmake)
target_compile_options(md-cell-size-scan PRIVATE ${GRANULAR_MD_ARCH} -ffp-contract=off)

# Benchmark tool (benchmarks/md): memory latency and parallelism of the machine, for the bounds of
# the event loop at large N.
add_executable(md-memory-chase ${CMAKE_SOURCE_DIR}/benchmarks/md/memory_chase.cpp)
target_include_directories(md-memory-chase PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(md-memory-chase PRIVATE ${GRANULAR_MD_ARCH})
