find_package(Boost REQUIRED)
sot_test(viewer_frame_test SOURCES frame_test.cc json_test.cc LIBS Sot::sot_viewer)
sot_test(viewer_web_server_test SOURCES web_server_test.cc replay_source_test.cc ws_client.cc LIBS Sot::sot_viewer Boost::headers)
