sot_plugin(sot-test-entities SOURCES test_entities.cc)
sot_test(graph_signal_test SOURCES signal_test.cc LIBS Sot::sot_graph)
sot_test(graph_pool_test SOURCES pool_test.cc LIBS Sot::sot_graph DEPENDS sot-test-entities)
sot_test(graph_engine_test SOURCES engine_test.cc LIBS Sot::sot_graph)
sot_test(graph_allocation_test SOURCES allocation_test.cc LIBS Sot::sot_graph Sot::allocation_counter)
sot_test(graph_profile_test SOURCES profile_test.cc LIBS Sot::sot_graph Sot::allocation_counter)
sot_test(graph_plan_test SOURCES plan_test.cc LIBS Sot::sot_graph)

# A plugin built by a third party against the exported package, then loaded by the engine.
set(_example_build ${PROJECT_BINARY_DIR}/example_plugin)
add_test(NAME graph_example_plugin_build
  COMMAND ${CMAKE_COMMAND} -E env CCACHE_DISABLE=1
    sh -c "${CMAKE_COMMAND} -S ${PROJECT_SOURCE_DIR}/tests/example_plugin -B ${_example_build} -G Ninja -DStackOfTasks_DIR=${PROJECT_BINARY_DIR} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER} && ${CMAKE_COMMAND} --build ${_example_build}")
set_tests_properties(graph_example_plugin_build PROPERTIES FIXTURES_SETUP example_plugin LABELS unit TIMEOUT 300)
sot_test(graph_example_plugin_test SOURCES example_plugin_test.cc LIBS Sot::sot_graph)
set_tests_properties(graph_example_plugin_test PROPERTIES FIXTURES_REQUIRED example_plugin)
set_property(TEST graph_example_plugin_test APPEND PROPERTY ENVIRONMENT "SOT_EXAMPLE_PLUGIN=${_example_build}/sot-example.so")
