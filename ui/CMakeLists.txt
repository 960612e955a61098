# ui/: Qt widgets, OpenGL rendering, editing tools. The renderer (ui/src/render) needs only GL, so the
# headless `slalom render` shares it through an EGL surfaceless context.
set(CMAKE_AUTOMOC ON)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Charts)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
file(GLOB_RECURSE SLALOM_UI_SOURCES CONFIGURE_DEPENDS src/*.cpp include/slalom/ui/*.hpp)
add_library(slalom_ui STATIC ${SLALOM_UI_SOURCES})
target_include_directories(slalom_ui PUBLIC include)
target_link_libraries(slalom_ui
  PUBLIC slalom_scene slalom_planning Qt6::Core Qt6::Gui Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Charts
         OpenGL::OpenGL OpenGL::EGL)
# The playback dock draws the aircraft with assets/meshes/aircraft.obj; installed, scene::asset_dir() finds
# it under the prefix instead.
# Eigen and the Qt widget headers, parsed once instead of in every file (about 2.5 s and 5 s of CPU each).
target_precompile_headers(slalom_ui PRIVATE <Eigen/Dense> <QWidget> <QString> <QVBoxLayout> <QLabel> <QTimer>)
target_compile_definitions(slalom_ui PRIVATE SLALOM_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
