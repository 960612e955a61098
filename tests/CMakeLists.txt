find_package(GTest REQUIRED)
include(GoogleTest)

# Where tests find fixtures: the repo's assets and the shared real data beside the clone.
set(SLALOM_TEST_DEFINES
  SLALOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SLALOM_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")

# One GoogleTest executable per library: tests/<lib>/*.cpp.
function(slalom_library_tests lib)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${lib}/*.cpp)
  if(NOT sources)
    return()
  endif()
  set(target slalom_${lib}_tests)
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE ${ARGN} GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE ${SLALOM_TEST_DEFINES} SLALOM_CLI="$<TARGET_FILE:slalom>")
  add_dependencies(${target} slalom)
  add_test(NAME ${lib} COMMAND ${target} --gtest_color=no)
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
  slalom_library_tests(ui slalom_ui)
  add_subdirectory(bench)
endif()

add_test(NAME layering
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
