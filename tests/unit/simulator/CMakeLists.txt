sot_test(test_simulator_scene SOURCES scene_test.cc LIBS Sot::sot_simulator LABELS simulator)
sot_test(test_simulator_reference_guard SOURCES reference_guard_test.cc LIBS Sot::sot_simulator LABELS simulator)
sot_test(test_simulator_robot_description SOURCES robot_description_test.cc LIBS Sot::sot_simulator LABELS simulator)
sot_test(test_simulator_person SOURCES person_test.cc LIBS Sot::sot_simulator LABELS simulator)
sot_test(test_simulator_physics SOURCES simulation_test.cc LIBS Sot::sot_simulator LABELS simulator TIMEOUT 200)
sot_test(test_simulator_divergence SOURCES divergence_test.cc LIBS Sot::sot_simulator Sot::allocation_counter LABELS simulator)
sot_test(test_simulator_control_loop SOURCES control_loop_test.cc LIBS Sot::sot_simulator LABELS simulator DEPENDS hold_posture_controller)
sot_test(test_simulator_csv_log SOURCES csv_log_test.cc LIBS Sot::sot_simulator LABELS simulator)
# The servo and the solver are private to the simulator: built here from their sources.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
sot_test(test_simulator_joint_servo
  SOURCES joint_servo_test.cc ${PROJECT_SOURCE_DIR}/simulator/src/joint_servo.cc
  LIBS PkgConfig::BULLET LABELS simulator)
target_include_directories(test_simulator_joint_servo PRIVATE ${PROJECT_SOURCE_DIR}/simulator/src)
sot_test(test_simulator_multi_body_pgs_solver
  SOURCES multi_body_pgs_solver_test.cc ${PROJECT_SOURCE_DIR}/simulator/src/multi_body_pgs_solver.cc
          ${PROJECT_SOURCE_DIR}/simulator/src/joint_servo.cc
  LIBS PkgConfig::BULLET Eigen3::Eigen LABELS simulator)
target_include_directories(test_simulator_multi_body_pgs_solver PRIVATE ${PROJECT_SOURCE_DIR}/simulator/src)
sot_test(test_simulator_contact_solve
  SOURCES contact_solve_test.cc
  LIBS PkgConfig::BULLET Eigen3::Eigen Sot::sot_simulator Sot::sot_model LABELS simulator)
target_include_directories(test_simulator_contact_solve PRIVATE ${PROJECT_SOURCE_DIR}/simulator/src)
sot_test(test_simulator_sensor_model SOURCES sensor_model_test.cc LIBS Sot::sot_simulator LABELS simulator)
