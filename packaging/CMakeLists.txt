# Installs like a Debian desktop program, and CPack makes the .deb. `cmake --install` puts the two
# programs in bin/ (slalom-bench stays a developer tool), the shipped assets in share/slalom-studio (where
# scene::asset_dir() finds them, relative to the program), a menu entry with its icon, and the CLI's man page.
include(GNUInstallDirs)
# Install and CPack take what was built and never start a build: the installed_deb test runs cpack from
# CTest, beside other tests, after the build.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON PARENT_SCOPE)

install(TARGETS slalom RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET slalom-studio)
  install(TARGETS slalom-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES slalom-studio.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES slalom-studio.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
endif()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/courses ${PROJECT_SOURCE_DIR}/assets/meshes ${PROJECT_SOURCE_DIR}/assets/maps
        DESTINATION ${CMAKE_INSTALL_DATADIR}/slalom-studio
        PATTERN "*.py" EXCLUDE)

# The man page carries the project's version; Debian ships man pages compressed.
set(man_page ${CMAKE_CURRENT_BINARY_DIR}/slalom.1)
configure_file(slalom.1 ${man_page}.in @ONLY)
add_custom_command(OUTPUT ${man_page}.gz
  COMMAND ${CMAKE_COMMAND} -E copy ${man_page}.in ${man_page}
  COMMAND gzip -9nf ${man_page}
  DEPENDS ${man_page}.in VERBATIM)
add_custom_target(slalom_man_page ALL DEPENDS ${man_page}.gz)
install(FILES ${man_page}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME slalom-studio)
set(CPACK_PACKAGE_VENDOR "Slalom Studio")
set(CPACK_PACKAGE_CONTACT "Slalom Studio developers <slalom-studio@example.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "design 3D air slalom courses for small fixed-wing UAVs")
set(CPACK_PACKAGE_DESCRIPTION
    "Slalom Studio is a course editor (slalom-studio) and a headless command-line tool (slalom) for 3D\n\"air slalom\" courses: gates and obstacles that a small fixed-wing UAV flies through. A two-phase\nmotion planner (global lattice A*, local motion-primitive search, replanning around newly sensed\nobstacles) plans and flies each course in simulation; `slalom check` flies a repository of courses in\nCI and writes JUnit XML.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# dpkg-shlibdeps finds the libraries the programs link (the run-time packages, never -dev); Mesa's GL
# and EGL drivers are loaded at run time, so it cannot see them.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libgl1-mesa-dri, libegl-mesa0")
include(CPack)
