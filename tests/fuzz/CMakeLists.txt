# libFuzzer targets, a project of their own so that the whole of planning/ and scene/ is built with clang
# and instrumented. Use tests/fuzz/run.sh TARGET SECONDS (docs/fuzzing.md).
cmake_minimum_required(VERSION 3.25)
project(SlalomFuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

add_compile_options(-Wall -Wextra -Wpedantic -Werror -fsanitize=fuzzer-no-link,address -fno-omit-frame-pointer)
add_link_options(-fsanitize=address)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
set(SLALOM_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../..)
add_subdirectory(${SLALOM_ROOT}/planning planning)
add_subdirectory(${SLALOM_ROOT}/scene scene)
find_package(octomap REQUIRED)

foreach(target fuzz_course fuzz_mesh fuzz_octomap)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE slalom_scene)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
