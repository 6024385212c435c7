#pragma once
// Refuses joint references the servos must never see: a non-finite value holds the
// previous reference, an out-of-limit one is clamped. Counts both and reports the first
// occurrence of each on stderr.

#include <cstdint>
#include <string>
#include <vector>

namespace sot::simulator {

class ReferenceGuard {
 public:
  ReferenceGuard(std::vector<std::string> jointNames, std::vector<double> lower, std::vector<double> upper);

  // Filters `requested` into `accepted` (which holds the previous references on entry).
  void filter(const std::vector<double>& requested, std::vector<double>& accepted, double time);

  std::int64_t heldCount() const { return held_; }
  std::int64_t clampedCount() const { return clamped_; }
  std::int64_t wrongSizeCount() const { return wrongSize_; }
  std::string summary() const;

 private:
  std::vector<std::string> names_;
  std::vector<double> lower_, upper_;
  std::int64_t held_ = 0, clamped_ = 0, wrongSize_ = 0;
};

}  // namespace sot::simulator
