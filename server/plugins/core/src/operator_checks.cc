#include <sot/core/operator_checks.hh>

#include <sot/graph/types.hh>

namespace sot::core {

void checkSameSize(const std::string& entity, Eigen::Index first, Eigen::Index second) {
  if (first != second) {
    throw GraphError(entity + ".sout: sin1 has " + std::to_string(first) + " entries, sin2 has " +
                     std::to_string(second));
  }
}

}  // namespace sot::core
