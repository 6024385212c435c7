add_library(sot_solver_samples STATIC sample_stacks.cc)
target_include_directories(sot_solver_samples PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sot_solver_samples PUBLIC Sot::sot_solver)
sot_target_warnings(sot_solver_samples)

sot_test(solver_hierarchical_test SOURCES hierarchical_solver_test.cc
  LIBS sot_solver_samples)
sot_test(solver_reference_test SOURCES reference_solver_test.cc
  LIBS sot_solver_samples)
