cmake_minimum_required(VERSION 3.18)
project(granular_shocks VERSION 0.1.0 LANGUAGES C CXX)

# Release with -O3 unless the user asks otherwise.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_compile_options(-Wall -Wextra -Wpedantic)

find_package(HDF5 REQUIRED COMPONENTS C HL)
find_package(CLI11 CONFIG REQUIRED)

# record_git_commit(target path...): the target records the version and the last git commit of its own
# sources (the paths, their Markdown excepted), regenerated at every build and written only when it
# changes. So a commit to one engine leaves the other's binary, and the workflow's runs of it, alone.
function(record_git_commit target)
  string(REPLACE ";" "," paths "${ARGN}")
  set(out ${CMAKE_BINARY_DIR}/generated/${target}_build_info.cpp)
  add_custom_target(${target}_build_info
    COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${out} -DVERSION=${PROJECT_VERSION} -DPATHS=${paths}
            -P ${CMAKE_SOURCE_DIR}/cmake/build_info.cmake
    BYPRODUCTS ${out}
    COMMENT "Recording the git commit of ${target}'s sources"
    VERBATIM)
  target_sources(${target} PRIVATE ${out})
  add_dependencies(${target} ${target}_build_info)
endfunction()

add_subdirectory(engines/common)
foreach(engine md continuum)
  if(EXISTS ${CMAKE_SOURCE_DIR}/engines/${engine}/CMakeLists.txt)
    add_subdirectory(engines/${engine})
  endif()
endforeach()

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
