# sot_decision: the case study's state machine (walk to the person, then physical interaction),
# a client of the coshell and of sot-planner. sot-decision: the server running it, serving
# Decision.idl. The client library's folder comes after this one: its target is linked by name.
# The planner's stubs are private: the public headers do not include them (PlannerReference).
sot_library(sot_decision
  SOURCES src/record.cc src/text.cc src/context.cc src/starting_state.cc src/planning_state.cc src/step_sequence.cc
          src/walking_state.cc src/switching_state.cc src/interacting_state.cc src/walking_together_state.cc
          src/state_table.cc src/decision_machine.cc
  PUBLIC_LIBS Sot::sot_client Sot::sot_orb
  PRIVATE_LIBS Sot::idl_PathPlanner)

find_package(Boost REQUIRED COMPONENTS program_options)
add_executable(sot-decision src/sot_decision_main.cc src/decision_servant.cc)
target_link_libraries(sot-decision PRIVATE sot_decision Sot::sot_orb Sot::idl_Decision Boost::program_options)
sot_target_warnings(sot-decision)
install(TARGETS sot-decision RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
