add_library(sot_solver_samples STATIC sample_stacks.cc)
target_include_directories(sot_solver_samples PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sot_solver_samples PUBLIC Sot::sot_solver)
sot_target_warnings(sot_solver_samples)

sot_test(solver_hierarchical_test SOURCES hierarchical_solver_test.cc
  LIBS sot_solver_samples)
sot_test(solver_reference_test SOURCES reference_solver_test.cc
  LIBS sot_solver_samples)
sot_test(solver_upper_profile_test SOURCES upper_profile_test.cc LIBS sot_solver_samples)
sot_test(solver_upper_cholesky_test SOURCES upper_cholesky_test.cc LIBS sot_solver_samples)
sot_test(solver_tree_cholesky_test SOURCES tree_cholesky_test.cc LIBS sot_solver_samples)
sot_test(solver_copy_rows_test SOURCES copy_rows_test.cc LIBS Sot::sot_solver)
sot_test(solver_damping_test SOURCES damping_test.cc LIBS Sot::sot_solver)
sot_test(solver_input_error_test SOURCES solver_input_error_test.cc LIBS Sot::sot_solver)
sot_test(solver_allocation_test SOURCES allocation_test.cc LIBS sot_solver_samples Sot::allocation_counter)

# The solver's tests again on its portable kernels, which a CPU with AVX2 and FMA would not run
# otherwise (SOT_SOLVER_PORTABLE, server/solver/src/avx2_kernels.hh).
foreach(test solver_hierarchical_test solver_upper_profile_test solver_upper_cholesky_test solver_damping_test
             solver_allocation_test)
  if(TEST ${test})
    add_test(NAME ${test}_portable COMMAND ${test})
    foreach(property ENVIRONMENT SKIP_REGULAR_EXPRESSION LABELS TIMEOUT)
      get_test_property(${test} ${property} value)
      if(property STREQUAL "ENVIRONMENT")
        list(APPEND value SOT_SOLVER_PORTABLE=1)
      endif()
      set_tests_properties(${test}_portable PROPERTIES ${property} "${value}")
    endforeach()
  endif()
endforeach()
