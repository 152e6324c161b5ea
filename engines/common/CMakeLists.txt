add_library(granular_common STATIC
  closures.cpp
  cli.cpp
  h5file.cpp)
# (build_info.hpp's version and commit are defined by each program: record_git_commit)
target_include_directories(granular_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
target_link_libraries(granular_common PUBLIC ${HDF5_HL_LIBRARIES} ${HDF5_C_LIBRARIES} CLI11::CLI11)
