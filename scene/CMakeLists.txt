# scene/: the course model, obstacles, environment, file I/O. Uses planning, OctoMap, assimp, JSON; never Qt.
find_package(octomap REQUIRED)
find_package(assimp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
file(GLOB_RECURSE SLALOM_SCENE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(slalom_scene STATIC ${SLALOM_SCENE_SOURCES})
target_include_directories(slalom_scene PUBLIC include)
target_include_directories(slalom_scene SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(slalom_scene
  PUBLIC slalom_planning
  PRIVATE ${OCTOMAP_LIBRARIES} assimp::assimp nlohmann_json::nlohmann_json)
# Eigen and JSON cost about 2.5 and 3.5 s of CPU in every file that includes them: parsed once (see planning/).
target_precompile_headers(slalom_scene PRIVATE <Eigen/Dense> <nlohmann/json.hpp> <filesystem> <string> <vector>)
