sot_library(sot_solver
  SOURCES
    src/hierarchical_solver.cc
    src/reference_solver.cc
    src/solve_report.cc
    src/solver_input_error.cc
    src/weighted_stack.cc
    src/damped_least_squares.cc
  PUBLIC_LIBS Eigen3::Eigen)
