// The solver's hottest kernels for CPUs with AVX2 and FMA (private to the solver): the reflector
// of reflector_kernels.hh, the profile solve of upper_profile.hh and the row norms of
// row_norms.hh, four rows to a register instead of two. avx2_kernels.cc is compiled with -mavx2 -mfma, so this header
// and that file include no Eigen and no header with functions (<cstddef> has types only): an inline function they
// shared with the portable code could leave an AVX instruction in the portable path.
#pragma once

#include <cstddef>

namespace sot::solver::kernels {

/// True when the CPU has AVX2 and FMA, and SOT_SOLVER_PORTABLE is not set in the environment
/// (which the tests use to run the portable kernels on such a CPU). Read once, at load.
extern const bool kUseAvx2Fma;

/// block ← block H, H = I − τ v vᵀ, v = [1; essential]: the column-major block of `rows` × `cols`
/// at `data`, columns `stride` apart. Only where kUseAvx2Fma.
void reflectColumnsAvx2(double* data, std::ptrdiff_t stride, std::ptrdiff_t rows, std::ptrdiff_t cols,
                        const double* essential, double tau);

/// UpperProfile's solve of a block of 4 × `packets` rows (packets 1 or 2), the same arithmetic:
/// the block, column-major at `rows` with columns `stride` apart, holds B on entry and B U⁻ᵀ on
/// return; U is n × n at `upper`, columns `upperStride` apart, with its profile's last columns
/// and diagonal inverses; `solvedEnd` is the end of n ints of scratch.
void solveProfileRowsAvx2(int packets, double* rows, std::ptrdiff_t stride, int n, const double* upper,
                          std::ptrdiff_t upperStride, const int* lastColumns, const double* inverseDiagonal,
                          int* solvedEnd);

/// row_norms.hh's squaredRowNorms: norms[0, rows) ← the squared norms of the rows of the block.
void squaredRowNormsAvx2(const double* data, std::ptrdiff_t stride, std::ptrdiff_t rows, std::ptrdiff_t cols,
                         double* norms);

}  // namespace sot::solver::kernels
