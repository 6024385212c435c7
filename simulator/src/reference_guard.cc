#include <sot/simulator/reference_guard.hh>

#include <cmath>
#include <iostream>
#include <sstream>

namespace sot::simulator {

ReferenceGuard::ReferenceGuard(std::vector<std::string> jointNames, std::vector<double> lower,
                               std::vector<double> upper)
    : names_(std::move(jointNames)), lower_(std::move(lower)), upper_(std::move(upper)) {}

void ReferenceGuard::filter(const std::vector<double>& requested, std::vector<double>& accepted, double time) {
  if (requested.size() != names_.size()) {
    if (wrongSize_++ == 0) {
      std::cerr << "sot-simulator: t=" << time << " s: " << requested.size() << " joint references instead of "
                << names_.size() << " refused, previous ones held\n";
    }
    return;
  }
  for (std::size_t j = 0; j < requested.size(); ++j) {
    const double value = requested[j];
    if (!std::isfinite(value)) {
      if (held_++ == 0) {
        std::cerr << "sot-simulator: t=" << time << " s: reference " << value << " for " << names_[j]
                  << " refused, previous reference " << accepted[j] << " held\n";
      }
    } else if (value < lower_[j] || value > upper_[j]) {
      const double clamped = value < lower_[j] ? lower_[j] : upper_[j];
      if (clamped_++ == 0) {
        std::cerr << "sot-simulator: t=" << time << " s: reference " << value << " for " << names_[j] << " outside ["
                  << lower_[j] << ", " << upper_[j] << "], clamped to " << clamped << "\n";
      }
      accepted[j] = clamped;
    } else {
      accepted[j] = value;
    }
  }
}

std::string ReferenceGuard::summary() const {
  std::ostringstream text;
  text << "refused references: " << held_ << " non-finite (held), " << clamped_ << " out of limits (clamped), "
       << wrongSize_ << " of wrong size";
  return text.str();
}

}  // namespace sot::simulator
