# The .deb as a user gets it: CPack builds it from BUILD_DIR, dpkg-deb unpacks it into a temporary prefix
# (no root, no dpkg database), and the installed slalom plans the installed default course there, finding
# everything under that prefix. Also checks the Depends: run-time libraries, never -dev packages.
# Arguments: -DCPACK=... -DBUILD_DIR=... -DWORK_DIR=... -DVERSION=...
function(fail)
  string(JOIN "" message ${ARGN})
  message(FATAL_ERROR "${message}")
endfunction()

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(JOIN " " command ${ARGN})
    fail("`${command}` exited ${rc}:\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
run(${CPACK} -G DEB -B "${WORK_DIR}/package" --config "${BUILD_DIR}/CPackConfig.cmake")
file(GLOB debs "${WORK_DIR}/package/*.deb")
list(LENGTH debs count)
if(NOT count EQUAL 1)
  fail("expected one .deb in ${WORK_DIR}/package, found ${count}: ${debs}")
endif()

run(dpkg-deb --field "${debs}" Package Version Depends)
set(fields "${out}")
message(STATUS "package fields:\n${fields}")
string(REGEX MATCH "Depends: [^\n]*" depends "${fields}")
if(NOT fields MATCHES "Package: slalom-studio" OR NOT fields MATCHES "Version: ${VERSION}")
  fail("the package is not slalom-studio ${VERSION}:\n${fields}")
endif()
if(depends MATCHES "-dev[ ,(]|-dev$")
  fail("the package depends on a development package: ${depends}")
endif()
foreach(library libqt6core6 libqt6widgets6 libassimp5 liboctomap libstdc\\+\\+6 libgl1-mesa-dri)
  if(NOT depends MATCHES "${library}")
    fail("Depends lacks ${library}: ${depends}")
  endif()
endforeach()

set(root "${WORK_DIR}/root")
run(dpkg-deb -x "${debs}" "${root}")
foreach(file bin/slalom bin/slalom-studio share/applications/slalom-studio.desktop
             share/icons/hicolor/scalable/apps/slalom-studio.svg share/man/man1/slalom.1.gz
             share/slalom-studio/courses/default.course.json share/slalom-studio/meshes/aircraft.obj
             share/slalom-studio/maps/geb079.bt)
  if(NOT EXISTS "${root}/usr/${file}")
    fail("the package lacks /usr/${file}")
  endif()
endforeach()
if(EXISTS "${root}/usr/bin/slalom-bench")
  fail("slalom-bench is a developer tool; the package must not install it")
endif()
file(READ "${root}/usr/share/applications/slalom-studio.desktop" desktop)
foreach(line "Type=Application" "Exec=slalom-studio %f" "Icon=slalom-studio")
  if(NOT desktop MATCHES "\n${line}\n")
    fail("the desktop entry lacks ${line}")
  endif()
endforeach()

execute_process(COMMAND desktop-file-validate "${root}/usr/share/applications/slalom-studio.desktop"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out STREQUAL "")
  fail("desktop-file-validate rejects the desktop entry (${rc}):\n${out}")
endif()

# Without a window system the studio says so and exits 2; it must not crash in the 3D view.
foreach(platform "offscreen" "")
  execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY QT_QPA_PLATFORM=${platform}
                          "${root}/usr/bin/slalom-studio"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out TIMEOUT 60)
  if(NOT rc EQUAL 2 OR NOT out MATCHES "slalom-studio: ")
    fail("slalom-studio without a display (QT_QPA_PLATFORM='${platform}') exited ${rc}:\n${out}")
  endif()
endforeach()

run("${root}/usr/bin/slalom" --version)
if(NOT out MATCHES "^slalom ${VERSION}")
  fail("slalom --version printed: ${out}")
endif()
run("${root}/usr/bin/slalom-studio" --version)
if(NOT out MATCHES "^slalom-studio ${VERSION}")
  fail("slalom-studio --version printed: ${out}")
endif()

# Run from the temporary root, away from the source tree: the course and its paths come from the package.
run("${root}/usr/bin/slalom" plan "${root}/usr/share/slalom-studio/courses/default.course.json"
    --out "${WORK_DIR}/out" --quiet)
file(READ "${WORK_DIR}/out/report.json" report)
string(JSON status GET "${report}" status)
string(JSON gates_passed GET "${report}" gates_passed)
string(JSON gates_total GET "${report}" gates_total)
if(NOT status STREQUAL "ok" OR NOT gates_passed EQUAL gates_total)
  fail("the installed slalom did not fly the installed default course: status ${status}, ${gates_passed}/${gates_total} gates")
endif()
message(STATUS "installed slalom flew the installed default course: ${gates_passed}/${gates_total} gates")
