sot_test(pattern_generator_preview_test SOURCES preview_controller_test.cc LIBS sot_walking)
sot_test(pattern_generator_footstep_test SOURCES footstep_plan_test.cc LIBS sot_walking)
sot_test(pattern_generator_leg_ik_test SOURCES leg_inverse_kinematics_test.cc LIBS sot_walking)
sot_test(pattern_generator_walk_test SOURCES walk_generator_test.cc LIBS sot_walking)
sot_test(pattern_generator_stabilizer_test SOURCES stabilizer_test.cc LIBS sot_walking Sot::sot_graph DEPENDS sot-pattern-generator)
sot_test(pattern_generator_entity_test SOURCES pattern_generator_test.cc LIBS sot_walking Sot::sot_graph DEPENDS sot-pattern-generator)
sot_test(pattern_generator_velocity_test SOURCES velocity_walk_test.cc LIBS sot_walking Sot::sot_graph DEPENDS sot-pattern-generator)

# In the Bullet simulation (minutes under load).
sot_test(pattern_generator_walk_simulated_test
  SOURCES walk_simulated_test.cc ${PROJECT_SOURCE_DIR}/tests/bench/pattern_generator/simulated_walk.cc
  LIBS sot_walking Sot::sot_simulator TIMEOUT 1500 LABELS simulation
  INCLUDES ${PROJECT_SOURCE_DIR}/tests/bench/pattern_generator)

# With the SoT in the loop: the bridge's controller driving the simulation.
sot_test(pattern_generator_walk_sot_test SOURCES walk_sot_test.cc
  LIBS Sot::sot_openhrp Sot::sot_simulator Sot::sot_model TIMEOUT 2400 LABELS simulation DEPENDS sot-pattern-generator sot-core sot-dynamic)
