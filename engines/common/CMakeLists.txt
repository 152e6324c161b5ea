add_library(granular_common STATIC
  closures.cpp
  cli.cpp
  h5file.cpp
  ${CMAKE_BINARY_DIR}/generated/build_info.cpp)
add_dependencies(granular_common build_info)
set_source_files_properties(${CMAKE_BINARY_DIR}/generated/build_info.cpp PROPERTIES GENERATED TRUE)
target_include_directories(granular_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
target_link_libraries(granular_common PUBLIC ${HDF5_HL_LIBRARIES} ${HDF5_C_LIBRARIES} CLI11::CLI11 Eigen3::Eigen)
