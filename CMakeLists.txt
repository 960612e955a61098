cmake_minimum_required(VERSION 3.25)
project(SlalomStudio VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

# The sanitizer build compiles only planning/ and scene/ and their tests.
option(SLALOM_BUILD_UI "Build ui/, the GUI and the render/bench executables" ON)
option(SLALOM_BUILD_TESTS "Build the tests" ON)
option(SLALOM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Warnings stop the build only where we control the compiler (scripts/test.sh, CI): a user's newer GCC may
# warn where ours does not.
option(SLALOM_WERROR "Treat compiler warnings as errors" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(SLALOM_WERROR)
  add_compile_options(-Werror)
endif()
if(SLALOM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_subdirectory(planning)
add_subdirectory(scene)
if(SLALOM_BUILD_UI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
if(SLALOM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
