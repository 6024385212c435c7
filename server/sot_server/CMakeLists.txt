# sot-server: engine, plugins and coshell with a tick loop, no robot.
find_package(Boost REQUIRED COMPONENTS program_options)
add_executable(sot-server src/sot_server_main.cc)
target_link_libraries(sot-server PRIVATE Sot::sot_coshell Boost::program_options)
sot_target_warnings(sot-server)
install(TARGETS sot-server RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
