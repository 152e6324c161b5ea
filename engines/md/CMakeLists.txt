# The event-driven MD engine granular-md (SPEC sections 1, 3, 7): a library (used by the tests)
# and the executable.
add_library(granular_md STATIC simulation.cpp setup.cpp sampler.cpp cell_size.cpp)
target_include_directories(granular_md PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(granular_md PUBLIC granular_common)

add_executable(granular-md main.cpp)
target_link_libraries(granular-md PRIVATE granular_md)
