# sot-pattern-generator: the PatternGenerator (pg) and Stabilizer entities. The algorithms are
# plain classes in a static library of their own, tested and benchmarked without the graph.
add_library(sot_walking STATIC
  src/preview_controller.cc
  src/footstep_plan.cc
  src/gait_schedule.cc
  src/leg_inverse_kinematics.cc
  src/whole_body_ik.cc
  src/walk_generator.cc
  src/velocity_steps.cc
  src/ankle_damping_control.cc)
target_include_directories(sot_walking PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sot_walking PUBLIC Sot::sot_model Eigen3::Eigen)
sot_target_warnings(sot_walking)

sot_plugin(sot-pattern-generator SOURCES src/pattern_generator.cc src/stabilizer.cc LIBS sot_walking)
