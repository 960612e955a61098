# The executables are thin: argument parsing and wiring. The work lives in the libraries.

# slalom_version.hpp: SLALOM_VERSION and SLALOM_GIT_REVISION for --version, refreshed at every build so the
# revision never goes stale.
set(SLALOM_VERSION_HEADER ${CMAKE_CURRENT_BINARY_DIR}/version/slalom_version.hpp)
add_custom_target(slalom_version_header
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUT=${SLALOM_VERSION_HEADER} -P ${CMAKE_CURRENT_SOURCE_DIR}/version.cmake
  BYPRODUCTS ${SLALOM_VERSION_HEADER}
  COMMENT "" VERBATIM)
add_library(slalom_version INTERFACE)
target_include_directories(slalom_version INTERFACE ${CMAKE_CURRENT_BINARY_DIR}/version)
add_dependencies(slalom_version slalom_version_header)

file(GLOB SLALOM_CLI_SOURCES CONFIGURE_DEPENDS slalom/*.cpp)
add_executable(slalom ${SLALOM_CLI_SOURCES})
target_link_libraries(slalom PRIVATE slalom_scene slalom_planning slalom_version)
if(SLALOM_BUILD_UI)
  target_link_libraries(slalom PRIVATE slalom_ui)
  target_compile_definitions(slalom PRIVATE SLALOM_HAVE_RENDER=1)

  file(GLOB SLALOM_STUDIO_SOURCES CONFIGURE_DEPENDS studio/*.cpp)
  add_executable(slalom-studio ${SLALOM_STUDIO_SOURCES})
  target_link_libraries(slalom-studio PRIVATE slalom_ui slalom_version)
endif()
