# bench_multihost: the coshell across the test hosts' link beside loopback, and the decision
# server's recovery from a cut link (needs root for the network namespaces).
if(NOT TARGET _sot)
  return()  # it measures through the Python client
endif()
add_executable(bench_multihost bench_multihost.cc)
target_compile_definitions(bench_multihost PRIVATE SOT_BUILD_DIR="${PROJECT_BINARY_DIR}" SOT_PYTHON_DIR="${SOT_PYTHON_DIR}")
target_link_libraries(bench_multihost PRIVATE Sot::source_tree)
target_include_directories(bench_multihost PRIVATE ${PROJECT_SOURCE_DIR}/tests)
set_target_properties(bench_multihost PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
add_dependencies(bench_multihost sot-simulator sot-planner sot-decision sot-openhrp-controller _sot)
sot_target_warnings(bench_multihost)
