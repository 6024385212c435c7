// Size checks shared by the small operators.
#pragma once

#include <Eigen/Core>

#include <string>

namespace sot::core {

// Throws "NAME.sout: sin1 has A entries, sin2 has B" unless the sizes agree.
void checkSameSize(const std::string& entity, Eigen::Index first, Eigen::Index second);

}  // namespace sot::core
