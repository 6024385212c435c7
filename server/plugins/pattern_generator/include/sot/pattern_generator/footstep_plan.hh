// Footprints of a walk from relative steps, as `:stepseq dx dy dθ …` gives them, and the check
// that HRP-2 can make each step. A footprint is the ground projection of an ankle and the foot's yaw.
#pragma once

#include <Eigen/Core>

#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace sot::pattern_generator {

enum class Foot { Right, Left };
inline Foot otherFoot(Foot f) { return f == Foot::Right ? Foot::Left : Foot::Right; }
inline const char* footName(Foot f) { return f == Foot::Right ? "right" : "left"; }

struct Footprint {
  Foot foot = Foot::Right;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double yaw = 0;
};

// dx dy in the frame of the previous footprint (m), dθ in degrees.
struct RelativeStep {
  double dx = 0, dy = 0, dthetaDegrees = 0;
};

struct StepLimits {
  double maxStride = 0.3;                 // swing foot from its place beside the support foot, m
  double maxTurnDegrees = 30.0;           // yaw change per step
  double minLateralGap = 0.13;            // ankles, across the support foot's axis: the soles are 0.138 m wide
  double nominalWidth = 0.19;             // ankle to ankle, standing
  double firstFootprintTolerance = 0.03;  // the first triple must name where a foot stands
};

// Why a walk was refused: names the step (1-based, as in the command) and the reason.
class StepError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Empty if `step` (of the foot other than `support`, relative to `support`) is feasible;
// otherwise the reason, e.g. "the feet would cross: …".
std::string stepInfeasibility(const RelativeStep& step, Foot support, const StepLimits& limits);

// The footprint reached by `step` from `from`, of the other foot.
Footprint footprintAfter(const Footprint& from, const RelativeStep& step);

// The footprints to step on. `steps[0]` is relative to the waist's ground projection (x, y,
// yaw): the sign of its dy names the support foot (negative: right), which must stand there
// within the tolerance; it is replaced by where that foot really is. Each next step moves the
// other foot. Throws StepError for an infeasible step or a first triple naming no foot.
std::vector<Footprint> planFootprints(const Eigen::Vector3d& waistGround, const Footprint& right, const Footprint& left,
                                      std::span<const RelativeStep> steps, const StepLimits& limits);

}  // namespace sot::pattern_generator
