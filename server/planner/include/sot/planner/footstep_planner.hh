// Footsteps for HRP-2 from one standing pose to another, in the pattern generator's
// `pg.parsecmd :stepseq dx dy dθ …` convention (each triple relative to the previous footprint,
// θ in degrees, the first relative to the waist's ground projection).
//
//   const Pose2d goal = poseInFrontOf({2.0, 0.5, M_PI}, 0.5);   // facing the person, 0.5 m away
//   const std::vector<Step> steps = planFootsteps({0, 0, 0}, goal, std::nullopt);
//   client.runAndRead("pg.parsecmd :stepseq " + stepseqArguments(steps));
//
// Two ways are tried and the one with fewer steps kept: turn towards the goal, walk straight,
// turn to the goal's yaw; or move the waist along the straight line from start to goal, in as
// few equal increments as the limits allow (short, sideways or backward moves). The swing foot
// lands beside the waist pose of its increment; the last step brings the feet side by side.
#pragma once

#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace sot::planner {

// A pose on the ground, world frame: x, y (m), yaw (rad).
struct Pose2d {
  double x = 0, y = 0, yaw = 0;
};

enum class Foot { Right, Left };
inline Foot otherFoot(Foot f) { return f == Foot::Right ? Foot::Left : Foot::Right; }

// One triple of `:stepseq`: dx, dy (m) in the frame of the previous footprint, dθ (degrees).
struct Step {
  double dx = 0, dy = 0, dthetaDegrees = 0;
};

// Where a foot stands: the ground projection of its ankle and its yaw (world).
struct Footprint {
  Foot foot = Foot::Right;
  double x = 0, y = 0, yaw = 0;
};

// The robot standing, and what the pattern generator accepts (its own limits by default).
struct PlannerParameters {
  double maxStride = 0.3;        // swing ankle from its place beside the support ankle, m
  double maxTurnDegrees = 30.0;  // yaw change per step
  double minLateralGap = 0.13;   // ankles across the support foot's axis; less and the feet cross
  double feetWidth = 0.19;       // ankle to ankle, standing
  double ankleForward = 0.0095;  // ankles ahead of the waist's ground projection, HRP-2 half-sitting
  int maxSteps = 200;            // triples of a plan, the first included
};

// Bad input or an unreachable goal; what() says which and why.
class PlanningError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws PlanningError naming the first parameter that is not usable.
void checkParameters(const PlannerParameters& parameters);

// A plan from standing at `start` to standing at `goal`. Empty when the robot is there already
// (within 1 mm and 0.1°). `firstSwing`: the foot that moves first; nullopt: the one that gives
// the fewest steps (on a tie, the one on the side the robot first moves to). Throws
// PlanningError for a pose or parameter that is not usable, or a goal needing more than maxSteps.
std::vector<Step> planFootsteps(const Pose2d& start, const Pose2d& goal, std::optional<Foot> firstSwing,
                                const PlannerParameters& parameters = {});

// Where to stand `distance` m in front of a person at `person` (the way they face), facing them.
// Throws PlanningError unless the pose is finite and the distance positive.
Pose2d poseInFrontOf(const Pose2d& person, double distance);

// Empty if the pattern generator accepts `step` of the foot other than `support`; otherwise why.
std::string stepInfeasibility(const Step& step, Foot support, const PlannerParameters& parameters);

// The footprints the steps lead to, starting from standing at `start`, as the pattern generator
// composes them: the support foot first, then one per step.
std::vector<Footprint> footprintsOf(const Pose2d& start, std::span<const Step> steps);

// The waist's ground pose when standing on two side-by-side footprints.
Pose2d standingPose(const Footprint& a, const Footprint& b, const PlannerParameters& parameters = {});

// "0.0095 -0.095 0 0.2 0.19 0 …": the arguments of `pg.parsecmd :stepseq`, each number written
// so that it reads back exactly.
std::string stepseqArguments(std::span<const Step> steps);

// Angle wrapped into (-π, π].
double wrapAngle(double radians);

}  // namespace sot::planner
