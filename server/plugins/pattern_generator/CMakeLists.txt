# sot-pattern-generator: the PatternGenerator (pg) and Stabilizer entities. The algorithms are
# plain classes in a static library of their own, tested and benchmarked without the graph.
add_library(sot_walking STATIC
  preview_controller.cc
  footstep_plan.cc
  gait_schedule.cc
  leg_inverse_kinematics.cc
  whole_body_ik.cc
  walk_generator.cc
  ankle_damping_control.cc)
target_include_directories(sot_walking PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sot_walking PUBLIC Sot::sot_model Eigen3::Eigen)
sot_target_warnings(sot_walking)

sot_plugin(sot-pattern-generator SOURCES pattern_generator.cc stabilizer.cc LIBS sot_walking)
target_compile_definitions(sot-pattern-generator PRIVATE
  SOT_PG_DEFAULT_URDF="${PROJECT_SOURCE_DIR}/simulator/models/hrp2/hrp2.urdf")

# tests/CMakeLists.txt reaches tests/*/*; until tests/unit/plugins has a CMakeLists.txt of its
# own, this plugin's unit tests are added from here.
set(_pg_tests ${PROJECT_SOURCE_DIR}/tests/unit/plugins/pattern_generator)
if(SOT_BUILD_TESTS AND EXISTS ${_pg_tests}/CMakeLists.txt AND NOT EXISTS ${PROJECT_SOURCE_DIR}/tests/unit/plugins/CMakeLists.txt
   AND NOT "tests/unit/plugins/pattern_generator" IN_LIST SOT_SKIP_DIRS)
  add_subdirectory(${_pg_tests} ${PROJECT_BINARY_DIR}/tests/unit/plugins/pattern_generator)
endif()
