# sot-viewer: the robot in the browser, live (a CORBA observer of the running system) or replayed
# from a recording; an HTTP + WebSocket server (Boost.Beast) for the page under web/.
find_package(Boost REQUIRED COMPONENTS program_options)

sot_library(sot_viewer
  SOURCES
    src/frame.cc
    src/json.cc
    src/web_server.cc
    src/graph_drawing.cc
    src/source.cc
    src/live_source.cc
    src/replay_source.cc
  PUBLIC_LIBS Threads::Threads
  PRIVATE_LIBS Boost::headers Sot::sot_client Sot::sot_orb Sot::idl_OpenHRP Sot::idl_Decision)

add_executable(sot-viewer src/sot_viewer_main.cc)
target_link_libraries(sot-viewer PRIVATE sot_viewer Sot::sot_orb Boost::program_options)
target_compile_definitions(sot-viewer PRIVATE
  SOT_VIEWER_WEB_ROOT="${CMAKE_CURRENT_SOURCE_DIR}/web"
  SOT_VIEWER_VENDOR_ROOT="${CMAKE_CURRENT_SOURCE_DIR}/node_modules"
  SOT_VIEWER_MODEL_ROOT="${PROJECT_SOURCE_DIR}/models/hrp2")
sot_target_warnings(sot-viewer)
install(TARGETS sot-viewer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
