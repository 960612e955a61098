find_package(GTest REQUIRED)
include(GoogleTest)

# Where tests find fixtures: the repo's assets and the shared real data beside the clone.
set(SLALOM_TEST_DEFINES
  SLALOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SLALOM_PROJECT_VERSION="${PROJECT_VERSION}"
  SLALOM_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")

# One GoogleTest executable per library: tests/<lib>/*.cpp.
function(slalom_library_tests lib)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${lib}/*.cpp)
  if(NOT sources)
    return()
  endif()
  if(lib STREQUAL "app" AND SLALOM_SANITIZE)
    # Under the sanitizers, of the CLI's suites only those that feed it bad input: the others fly whole
    # courses through the planning/ and scene/ code whose own tests run here too, and took half of this
    # pass (CliCheck alone 103 s of its 331 s of tests; the CLI tests 168 s of its 694 s of compiling).
    list(FILTER sources INCLUDE REGEX "/cli_(hostile|validate|help)_test\\.cpp$")
  endif()
  set(target slalom_${lib}_tests)
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE ${ARGN} GTest::gtest GTest::gmock GTest::gtest_main)
  # GoogleTest and Eigen cost about 2.5 s of CPU each in every test file: parsed once per executable; so
  # does the JSON library in the scene and CLI tests, where most files read a course or a report.
  target_precompile_headers(${target} PRIVATE <gtest/gtest.h> <Eigen/Dense>)
  if(lib STREQUAL "scene" OR lib STREQUAL "app")
    target_precompile_headers(${target} PRIVATE <nlohmann/json.hpp>)
  endif()
  if(SLALOM_SANITIZE)
    # The sanitizers check the code under test, compiled into planning/, scene/ and the CLI with all of
    # ASan and UBSan; the test code itself is linked with their runtimes but not instrumented. Instrumented,
    # it was half of this pass's compiling (export_gltf_test.cpp: 11.1 s plain, 26.6 s with ASan and UBSan).
    # GCC 12 at -O1 warns falsely that an inlined std::optional may be used uninitialized (it did with
    # use-after-scope off); the first pass, at -O2, keeps that warning.
    target_compile_options(${target} PRIVATE -fno-sanitize=all -Wno-maybe-uninitialized)
    # What the tests ask when the code they run is sanitized (__SANITIZE_ADDRESS__ speaks of their own).
    target_compile_definitions(${target} PRIVATE SLALOM_SANITIZED=1)
  endif()
  if(lib STREQUAL "app" OR lib STREQUAL "scene")
    # Their time is in the processes they start (the CLI) or the library code they call (scene/), not in
    # their own code: -O1 compiles them in a quarter to a third less CPU than -O2 (export_gltf_test.cpp
    # 12.2 -> 9.1 s).
    target_compile_options(${target} PRIVATE -O1)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      # With a PCH, GCC 12 raises false -Warray-bounds and -Wstringop-overflow inside libstdc++'s inlined
      # string concatenation (`std::string(SLALOM_CLI) + " " + args`): GCC PRs 105329, 105651.
      target_compile_options(${target} PRIVATE -Wno-array-bounds -Wno-stringop-overflow)
    endif()
  endif()
  target_compile_definitions(${target} PRIVATE ${SLALOM_TEST_DEFINES} SLALOM_CLI="$<TARGET_FILE:slalom>")
  add_dependencies(${target} slalom)
  if(lib STREQUAL "ui")
    # One process: two studio windows at once on one virtual display would take each other's focus.
    add_test(NAME ${lib} COMMAND ${target} --gtest_color=no)
    set_tests_properties(${lib} PROPERTIES COST 1000)  # the longest single test: started first, not last
  else()
    # One ctest test per GoogleTest test, so `ctest -j` spreads the long course-flying suites over the cores
    # instead of waiting for one executable. Listed when ctest runs, in its environment (the sanitizers').
    gtest_discover_tests(${target} EXTRA_ARGS --gtest_color=no DISCOVERY_MODE PRE_TEST)
  endif()
endfunction()

# OMPL is a reference in tests and benchmarks only, never linked by the product.
find_package(ompl QUIET)
add_library(slalom_ompl_reference INTERFACE)
if(ompl_FOUND)
  target_include_directories(slalom_ompl_reference SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(slalom_ompl_reference INTERFACE ${OMPL_LIBRARIES})
  target_compile_definitions(slalom_ompl_reference INTERFACE SLALOM_HAVE_OMPL=1)
endif()

slalom_library_tests(planning slalom_planning slalom_ompl_reference)
slalom_library_tests(scene slalom_scene)
# The CLI tests decode the PNGs `slalom render` writes with zlib (tests/support/png_image.hpp).
find_package(ZLIB REQUIRED)
slalom_library_tests(app slalom_scene ZLIB::ZLIB)
if(SLALOM_BUILD_UI)
  # QtTest's key clicks go through the shortcut map, as a user's keys do (undo from any widget).
  find_package(Qt6 REQUIRED COMPONENTS Test)
  slalom_library_tests(ui slalom_ui Qt6::Test)
  add_subdirectory(bench)
  # The .deb, unpacked into a temporary prefix; needs the whole build (run after `cmake --build`).
  add_test(NAME installed_deb
    COMMAND ${CMAKE_COMMAND} -DCPACK=${CMAKE_CPACK_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/installed_deb -DVERSION=${PROJECT_VERSION}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/app/installed_deb_test.cmake)
  set_tests_properties(installed_deb PROPERTIES TIMEOUT 600)
endif()

add_test(NAME layering
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
