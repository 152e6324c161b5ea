# C++ tests (GoogleTest), one folder per part of the engines; Python tests live in tests/python.
include(GoogleTest)
foreach(part common md continuum)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
