# sot-decision: the case study's state machine (walk to the person, then physical interaction),
# a client of the coshell and of sot-planner, serving Decision.idl.
# The client library's folder comes after this one: its target is linked by name.
if(NOT TARGET sot_orb OR NOT EXISTS ${PROJECT_SOURCE_DIR}/client/CMakeLists.txt OR "client" IN_LIST SOT_SKIP_DIRS)
  return()
endif()
find_package(Boost REQUIRED COMPONENTS program_options)
add_executable(sot-decision src/main.cc src/record.cc src/decision_machine.cc src/decision_servant.cc)
target_link_libraries(sot-decision PRIVATE Sot::sot_client Sot::sot_orb Sot::idl_PathPlanner Sot::idl_Decision
                      Boost::program_options)
sot_target_warnings(sot-decision)
install(TARGETS sot-decision RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
