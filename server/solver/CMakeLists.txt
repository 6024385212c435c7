sot_library(sot_solver
  SOURCES
    src/hierarchical_solver.cc
    src/reference_solver.cc
    src/solve_report.cc
    src/solver_input_error.cc
    src/weighted_stack.cc
    src/upper_cholesky.cc
    src/tree_cholesky.cc
    src/upper_profile.cc
    src/damped_least_squares.cc
    src/damped_triangle.cc
    src/full_column_rank_least_squares.cc
    src/avx2_kernels.cc
    src/avx2_support.cc
  PUBLIC_LIBS Eigen3::Eigen)
# Small dense kernels called every control period: -O3 is measurably faster than -O2 here.
target_compile_options(sot_solver PRIVATE -O3)
# The one file of kernels for CPUs with AVX2 and FMA, which the others call only on such a CPU.
set_source_files_properties(src/avx2_kernels.cc PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
