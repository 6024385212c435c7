sot_benchmark(bench_pattern_generator SOURCES bench_pattern_generator.cc LIBS sot_walking)

# Walks in the Bullet simulation (a plain harness: figures printed, nothing asserted).
add_library(sot_walking_simulated STATIC simulated_walk.cc)
target_include_directories(sot_walking_simulated PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sot_walking_simulated PUBLIC sot_walking Sot::sot_simulator)
sot_target_warnings(sot_walking_simulated)
add_executable(bench_walking_simulated walk_simulated_main.cc)
target_link_libraries(bench_walking_simulated PRIVATE sot_walking_simulated)
target_compile_definitions(bench_walking_simulated PRIVATE SOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(bench_walking_simulated PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
sot_target_warnings(bench_walking_simulated)
