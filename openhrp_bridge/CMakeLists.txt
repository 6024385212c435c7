# The SoT as the OpenHRP-style controller of the simulated robot: the `OpenHRP` device entity,
# the controller (engine + interpreter + coshell), the module sot-simulator loads, and
# sot-controller, which serves the same controller to a remote simulator over CORBA.
sot_library(sot_openhrp
  SOURCES src/device.cc src/leg_odometry.cc src/sot_controller.cc
  PUBLIC_LIBS Sot::sot_graph Sot::sot_script Sot::sot_controller_api Sot::sot_model
  PRIVATE_LIBS Sot::sot_coshell)

add_library(sot-openhrp-controller MODULE src/controller_plugin.cc)
set_target_properties(sot-openhrp-controller PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
target_link_libraries(sot-openhrp-controller PRIVATE Sot::sot_openhrp)
sot_target_warnings(sot-openhrp-controller)

add_executable(sot-controller src/sot_controller_main.cc)
find_package(Boost REQUIRED COMPONENTS program_options)
target_link_libraries(sot-controller PRIVATE Sot::sot_openhrp Sot::sot_simulator_corba Boost::program_options)
sot_target_warnings(sot-controller)
install(TARGETS sot-controller RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
