// The timeline of a walk, in samples: initial double support, then for each footprint a single
// support (the other foot swings onto it) and a double support, an optional closing step that
// brings the feet side by side, and a final hold. It answers, for any sample, the ZMP reference
// (ankle projections, quintic transitions in double support), both ankle poses (quintic swing,
// z = h·64·s³(1−s)³) and the contact phase.
#pragma once

#include <sot/pattern_generator/footstep_plan.hh>

#include <vector>

namespace sot::pattern_generator {

enum class ContactPhase { Double = 0, LeftSupport = 1, RightSupport = 2 };

// An ankle's pose: position and yaw (feet stay flat).
struct AnklePose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw = 0;
};

struct GaitTiming {
  double samplingPeriod = 0.005;
  double singleSupport = 0.78;
  double doubleSupport = 0.02;
  double initialHold = 1.0;           // ZMP kept still first, for the preview controller's anticipation
  double initialDoubleSupport = 1.0;  // then it moves onto the support foot
  double finalTransition = 0.1;       // ZMP to the middle of the feet after the last landing
  double finalHold = 2.5;             // from the last landing to the end of the walk
  double stepHeight = 0.05;
};

class GaitSchedule {
 public:
  // `footprints[0]` is the support foot's place (where it stands); the feet start at `right`
  // and `left` (ankle poses) with the ZMP at `initialZmp` (x, y). Adds a closing step when the
  // last two footprints are not side by side at `width`.
  GaitSchedule(const GaitTiming& timing, const AnklePose& right, const AnklePose& left,
               const Eigen::Vector2d& initialZmp, std::vector<Footprint> footprints, double width);

  int length() const { return length_; }  // samples, the last one included
  // ZMP reference (x, y) at sample k; the last value beyond the end.
  Eigen::Vector2d zmpReference(int k) const;
  void anklePoses(int k, AnklePose& right, AnklePose& left) const;
  ContactPhase contactPhase(int k) const;
  // The footprints stepped on, the closing one included (the first is the initial support).
  const std::vector<Footprint>& footprints() const { return footprints_; }
  // The same without the closing step: what a schedule with more steps starts from.
  std::vector<Footprint> plannedFootprints() const;
  int stepCount() const { return static_cast<int>(steps_.size()); }
  // First sample of the single support of footprint i ≥ 1, and its landing (last swing sample).
  int swingBegin(int i) const { return steps_[i - 1].begin; }
  int landing(int i) const { return steps_[i - 1].end; }
  // Footprints whose swing has not begun by sample k are dropped, the closing step too; the walk
  // then ends at the next double support. Returns false if there was nothing left to drop.
  bool stopAfter(int k);
  const GaitTiming& timing() const { return timing_; }
  // The ankle poses at the start.
  const AnklePose& initialAnkle(Foot f) const { return f == Foot::Right ? initialRight_ : initialLeft_; }

 private:
  struct Step {
    Foot swing;
    AnklePose from, to;
    int begin, end;  // single support [begin, end]
  };
  void build();

  GaitTiming timing_;
  AnklePose initialRight_, initialLeft_;
  Eigen::Vector2d initialZmp_;
  std::vector<Footprint> footprints_;
  bool closingStep_ = false;
  std::vector<Step> steps_;
  int holdSamples_ = 0, initialSamples_ = 0, singleSamples_ = 0, doubleSamples_ = 0, finalTransitionSamples_ = 0;
  int length_ = 0;
};

// Smooth 0 → 1 with zero velocity and acceleration at both ends.
double quinticBlend(double s);

}  // namespace sot::pattern_generator
