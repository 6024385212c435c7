#include "avx2_kernels.hh"

#include <cstdlib>

namespace sot::solver::kernels {

const bool kUseAvx2Fma = [] {
  __builtin_cpu_init();  // this initialiser may run before the one that would do it
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") && !std::getenv("SOT_SOLVER_PORTABLE");
}();

}  // namespace sot::solver::kernels
