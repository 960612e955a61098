# planning/: Eigen and the standard library only. No Qt, no scene types.
file(GLOB_RECURSE SLALOM_PLANNING_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(slalom_planning STATIC ${SLALOM_PLANNING_SOURCES})
target_include_directories(slalom_planning PUBLIC include)
target_link_libraries(slalom_planning PUBLIC Eigen3::Eigen)
# Eigen costs about 2.5 s of CPU in every file that includes it: parsed once here (CI builds on 2 cores).
target_precompile_headers(slalom_planning PRIVATE <Eigen/Dense> <algorithm> <cmath> <optional> <vector>)
