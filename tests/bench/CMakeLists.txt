# slalom-bench: one executable, one subcommand per file (bench_*.cpp registers itself), JSON on stdout.
find_package(benchmark QUIET)
file(GLOB SLALOM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(slalom-bench ${SLALOM_BENCH_SOURCES})
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(slalom-bench PRIVATE slalom_ui slalom_scene slalom_planning slalom_ompl_reference nlohmann_json::nlohmann_json
                      slalom_version)
target_compile_definitions(slalom-bench PRIVATE ${SLALOM_TEST_DEFINES})
target_precompile_headers(slalom-bench PRIVATE <Eigen/Dense> <nlohmann/json.hpp> <QString>)

# tests/ui/paper_page_test.cpp runs `slalom-bench paper --small`.
target_compile_definitions(slalom_ui_tests PRIVATE SLALOM_BENCH="$<TARGET_FILE:slalom-bench>")
add_dependencies(slalom_ui_tests slalom-bench)
