sot_library(sot_graph
  SOURCES
    src/types.cc src/signal.cc src/entity.cc src/pool.cc src/factory.cc
    src/plugin_loader.cc src/engine.cc src/suggest.cc src/value_text.cc src/access_policy.cc src/tick_profile.cc
  PUBLIC_LIBS Eigen3::Eigen Threads::Threads
  PRIVATE_LIBS ${CMAKE_DL_LIBS})
target_compile_definitions(sot_graph PRIVATE
  SOT_BUILD_PLUGIN_DIR="${SOT_PLUGIN_OUTPUT_DIR}"
  SOT_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_PREFIX}/${SOT_PLUGIN_INSTALL_DIR}")
