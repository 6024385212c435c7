# sot_planner: footstep planning for the pattern generator, plain C++ (no CORBA). sot-planner: the
# PathPlanner server over it, registered in the naming service.
sot_library(sot_planner SOURCES src/footstep_planner.cc)

find_package(Boost REQUIRED COMPONENTS program_options)
add_executable(sot-planner src/sot_planner_main.cc src/planner_servant.cc)
target_link_libraries(sot-planner PRIVATE sot_planner Sot::sot_orb Sot::idl_PathPlanner Boost::program_options)
sot_target_warnings(sot-planner)
install(TARGETS sot-planner RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
