// The kernels of avx2_kernels.hh, compiled with -mavx2 -mfma.
#include "avx2_kernels.hh"

#include <immintrin.h>

namespace sot::solver::kernels {
namespace {

// Rows [0, 4 Packets) of the block at `first` ← those rows of block H, the product with v held
// in registers.
template <int Packets> void reflectRowsOfBlock(double* first, std::ptrdiff_t stride, std::ptrdiff_t cols,
                                               const double* essential, double tau) {
  __m256d product[Packets];
  for (int p = 0; p < Packets; ++p) product[p] = _mm256_loadu_pd(first + 4 * p);
  for (std::ptrdiff_t c = 1; c < cols; ++c) {
    const __m256d entry = _mm256_broadcast_sd(essential + c - 1);
    const double* column = first + c * stride;
    for (int p = 0; p < Packets; ++p) product[p] = _mm256_fmadd_pd(entry, _mm256_loadu_pd(column + 4 * p), product[p]);
  }
  const __m256d scale = _mm256_set1_pd(tau);
  for (int p = 0; p < Packets; ++p) {
    product[p] = _mm256_mul_pd(product[p], scale);
    _mm256_storeu_pd(first + 4 * p, _mm256_sub_pd(_mm256_loadu_pd(first + 4 * p), product[p]));
  }
  for (std::ptrdiff_t c = 1; c < cols; ++c) {
    const __m256d entry = _mm256_broadcast_sd(essential + c - 1);
    double* column = first + c * stride;
    for (int p = 0; p < Packets; ++p)
      _mm256_storeu_pd(column + 4 * p, _mm256_fnmadd_pd(entry, product[p], _mm256_loadu_pd(column + 4 * p)));
  }
}

// The same for one row.
void reflectRow(double* first, std::ptrdiff_t stride, std::ptrdiff_t cols, const double* essential, double tau) {
  double product = first[0];
  for (std::ptrdiff_t c = 1; c < cols; ++c) product = __builtin_fma(essential[c - 1], first[c * stride], product);
  product *= tau;
  first[0] -= product;
  for (std::ptrdiff_t c = 1; c < cols; ++c)
    first[c * stride] = __builtin_fma(-essential[c - 1], product, first[c * stride]);
}

// Whether rows [0, 4 Packets) of the column at `column` are all zero (a NaN is not).
template <int Packets> bool isZero(const double* column) {
  const __m256d zero = _mm256_setzero_pd();
  int nonzero = 0;
  for (int p = 0; p < Packets; ++p)
    nonzero |= _mm256_movemask_pd(_mm256_cmp_pd(_mm256_loadu_pd(column + 4 * p), zero, _CMP_NEQ_UQ));
  return nonzero == 0;
}

template <int Packets> void solveProfileRows(double* rows, std::ptrdiff_t stride, int n, const double* upper,
                                             std::ptrdiff_t upperStride, const int* lastColumns,
                                             const double* inverseDiagonal, int* solvedEnd) {
  const auto column = [&](int c) { return rows + c * stride; };
  int last = n - 1;
  while (last >= 0 && isZero<Packets>(column(last))) --last;
  int* solvedBegin = solvedEnd;
  for (int k = last; k >= 0; --k) {
    const int end = lastColumns[k] < last ? lastColumns[k] : last;
    const int* const from = solvedBegin;
    const int* to = from;
    while (to != solvedEnd && *to <= end) ++to;
    if (from == to && isZero<Packets>(column(k))) continue;
    __m256d sum[Packets];
    __m256d otherSum[Packets];
    for (int p = 0; p < Packets; ++p) {
      sum[p] = _mm256_loadu_pd(column(k) + 4 * p);
      otherSum[p] = _mm256_setzero_pd();
    }
    const int* j = from;
    for (; j + 1 < to; j += 2) {
      const __m256d first = _mm256_broadcast_sd(upper + k + j[0] * upperStride);
      const __m256d second = _mm256_broadcast_sd(upper + k + j[1] * upperStride);
      for (int p = 0; p < Packets; ++p) {
        sum[p] = _mm256_fnmadd_pd(first, _mm256_loadu_pd(column(j[0]) + 4 * p), sum[p]);
        otherSum[p] = _mm256_fnmadd_pd(second, _mm256_loadu_pd(column(j[1]) + 4 * p), otherSum[p]);
      }
    }
    if (j != to) {
      const __m256d entry = _mm256_broadcast_sd(upper + k + *j * upperStride);
      for (int p = 0; p < Packets; ++p) sum[p] = _mm256_fnmadd_pd(entry, _mm256_loadu_pd(column(*j) + 4 * p), sum[p]);
    }
    const __m256d inverse = _mm256_broadcast_sd(inverseDiagonal + k);
    for (int p = 0; p < Packets; ++p)
      _mm256_storeu_pd(column(k) + 4 * p, _mm256_mul_pd(_mm256_add_pd(sum[p], otherSum[p]), inverse));
    *--solvedBegin = k;
  }
}

template <int Packets>
void squaredRowNormsOfRows(const double* first, std::ptrdiff_t stride, std::ptrdiff_t cols, double* norms) {
  __m256d sum[Packets];
  for (int p = 0; p < Packets; ++p) sum[p] = _mm256_setzero_pd();
  for (std::ptrdiff_t c = 0; c < cols; ++c) {
    for (int p = 0; p < Packets; ++p) {
      const __m256d entry = _mm256_loadu_pd(first + c * stride + 4 * p);
      sum[p] = _mm256_fmadd_pd(entry, entry, sum[p]);
    }
  }
  for (int p = 0; p < Packets; ++p) _mm256_storeu_pd(norms + 4 * p, sum[p]);
}

}  // namespace

void squaredRowNormsAvx2(const double* data, std::ptrdiff_t stride, std::ptrdiff_t rows, std::ptrdiff_t cols,
                         double* norms) {
  std::ptrdiff_t first = 0;
  for (; first + 8 <= rows; first += 8) squaredRowNormsOfRows<2>(data + first, stride, cols, norms + first);
  if (first + 4 <= rows) squaredRowNormsOfRows<1>(data + first, stride, cols, norms + first), first += 4;
  for (; first < rows; ++first) {
    double sum = 0;
    for (std::ptrdiff_t c = 0; c < cols; ++c)
      sum = __builtin_fma(data[first + c * stride], data[first + c * stride], sum);
    norms[first] = sum;
  }
}

void solveProfileRowsAvx2(int packets, double* rows, std::ptrdiff_t stride, int n, const double* upper,
                          std::ptrdiff_t upperStride, const int* lastColumns, const double* inverseDiagonal,
                          int* solvedEnd) {
  if (packets == 2)
    solveProfileRows<2>(rows, stride, n, upper, upperStride, lastColumns, inverseDiagonal, solvedEnd);
  else
    solveProfileRows<1>(rows, stride, n, upper, upperStride, lastColumns, inverseDiagonal, solvedEnd);
}

void reflectColumnsAvx2(double* data, std::ptrdiff_t stride, std::ptrdiff_t rows, std::ptrdiff_t cols,
                        const double* essential, double tau) {
  std::ptrdiff_t first = 0;
  for (; first + 16 <= rows; first += 16) reflectRowsOfBlock<4>(data + first, stride, cols, essential, tau);
  if (first + 8 <= rows) reflectRowsOfBlock<2>(data + first, stride, cols, essential, tau), first += 8;
  if (first + 4 <= rows) reflectRowsOfBlock<1>(data + first, stride, cols, essential, tau), first += 4;
  for (; first < rows; ++first) reflectRow(data + first, stride, cols, essential, tau);
}

}  // namespace sot::solver::kernels
