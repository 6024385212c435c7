# sot-simulator: HRP-2 in Bullet with an OpenHRP-style controller bridge.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
find_package(Boost REQUIRED COMPONENTS program_options)

# The controller API, header only: what a controller plugin builds against.
add_library(sot_controller_api INTERFACE)
add_library(Sot::sot_controller_api ALIAS sot_controller_api)
target_include_directories(sot_controller_api INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_property(GLOBAL APPEND PROPERTY SOT_EXPORTED_TARGETS sot_controller_api)
install(TARGETS sot_controller_api EXPORT SotTargets)

sot_library(sot_simulator
  SOURCES
    src/robot_description.cc
    src/scene.cc
    src/reference_guard.cc
    src/person.cc
    src/simulation.cc
    src/divergence_check.cc
    src/physics_world.cc
    src/robot_body.cc
    src/joint_servos.cc
    src/external_loads.cc
    src/force_sensors.cc
    src/waist_imu.cc
    src/joint_servo.cc
    src/joint_space_inverse_inertia.cc
    src/multi_body_lcp_solver.cc
    src/multi_body_pgs_solver.cc
    src/sensor_model.cc
  PUBLIC_LIBS Sot::sot_controller_api Eigen3::Eigen
  PRIVATE_LIBS Sot::sot_model PkgConfig::BULLET PkgConfig::URDFDOM)
target_sources(sot_simulator PRIVATE
  src/simulated_robot_io.cc
  src/control_loop.cc
  src/controller_library.cc
  src/csv_log.cc)
target_link_libraries(sot_simulator PRIVATE ${CMAKE_DL_LIBS})

# CORBA: the DynamicsSimulator servant, remote controllers, and the adaptor that serves
# an in-process Controller as an OpenHRP::Controller (for sot-controller).
sot_library(sot_simulator_corba
  SOURCES
    src/corba/corba_context.cc
    src/corba/dynamics_simulator_servant.cc
    src/corba/remote_controller.cc
    src/corba/simulator_server.cc
    src/corba/remote_robot_io.cc
    src/corba/controller_servant.cc
    src/corba/controller_server.cc
  PUBLIC_LIBS Sot::sot_simulator
  PRIVATE_LIBS Sot::idl_OpenHRP Sot::sot_orb)
target_include_directories(sot_simulator_corba PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)

add_executable(sot-simulator src/sot_simulator_main.cc)
target_link_libraries(sot-simulator PRIVATE Sot::sot_simulator Sot::sot_simulator_corba Boost::program_options)
target_compile_definitions(sot-simulator PRIVATE
  SOT_SIMULATOR_DEFAULT_SCENE="${CMAKE_CURRENT_SOURCE_DIR}/scenes/default.scene")
sot_target_warnings(sot-simulator)

add_executable(sot-remote-controller src/sot_remote_controller_main.cc)
target_link_libraries(sot-remote-controller PRIVATE Sot::sot_simulator Sot::sot_simulator_corba Boost::program_options)
sot_target_warnings(sot-remote-controller)
install(TARGETS sot-simulator sot-remote-controller RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# A controller plugin that holds half-sitting: the smallest proof of the controller API.
add_library(hold_posture_controller MODULE plugins/hold_posture_controller.cc)
target_link_libraries(hold_posture_controller PRIVATE Sot::sot_controller_api)
set_target_properties(hold_posture_controller PROPERTIES PREFIX "")
sot_target_warnings(hold_posture_controller)

# The robot as the simulator had it: forward kinematics of a --log, for the report and the checks.
add_executable(sot-trace-kinematics src/sot_trace_kinematics_main.cc)
target_link_libraries(sot-trace-kinematics PRIVATE Sot::sot_model Boost::program_options)
sot_target_warnings(sot-trace-kinematics)
install(TARGETS sot-trace-kinematics RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
