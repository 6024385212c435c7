// A walk, sample by sample: footprints from the relative steps, the gait schedule, Kajita's
// preview control for the CoM, the whole-body IK of the references, and the multibody ZMP of
// the result. With correction passes (the two-stage preview), each pass runs a preview
// controller on the ZMP error of the previous one and adds its CoM offset.
//
// Samples are generated on demand and kept: sample(k) computes what k needs (the passes run
// ahead of each other by a preview horizon) and nothing more, so a tick costs one sample of each
// pass once the walk is under way. Buffers are sized when the walk is planned.
#pragma once

#include <sot/pattern_generator/gait_schedule.hh>
#include <sot/pattern_generator/preview_controller.hh>
#include <sot/pattern_generator/whole_body_ik.hh>

#include <sot/model/data.hh>

#include <memory>
#include <span>

namespace sot::pattern_generator {

struct WalkParameters {
  GaitTiming timing;
  double previewTime = 1.6;
  double comHeight = 0;  // above the ground; 0: the robot's own when the walk starts
  int zmpCorrectionPasses = 0;
  StepLimits limits;
};

struct WalkSample {
  Eigen::Vector3d com = Eigen::Vector3d::Zero(), comVelocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d zmpReference = Eigen::Vector3d::Zero(), zmpPlan = Eigen::Vector3d::Zero();
  AnklePose right, left;
  double waistYaw = 0;
  Eigen::VectorXd q;  // the whole-body reference (nq)
  ContactPhase phase = ContactPhase::Double;
};

class WalkGenerator {
 public:
  // Frames RLEG_LINK5 / LLEG_LINK5 (ankles) and RLEG_SOLE / LLEG_SOLE must exist.
  explicit WalkGenerator(const model::Model& model);
  ~WalkGenerator();

  // Plans a walk from the state q0. Throws StepError (infeasible step) or std::invalid_argument.
  void start(const Eigen::VectorXd& q0, std::span<const RelativeStep> steps, const WalkParameters& parameters);
  // Adds steps after the planned ones, keeping every sample up to `now`. Throws StepError if
  // a step is infeasible or the walk is already closing.
  void addSteps(int now, std::span<const RelativeStep> steps);
  // Ends the walk at the next double support after sample `now`; false if it already does.
  bool stop(int now);
  // On-line walking: the footprints whose swing has not begun by sample `now` replaced by `steps`
  // (relative to the last footprint kept; none: the walk closes with its next step, feet side by
  // side), every sample up to `now` kept. False if the walk's last step has begun. Throws
  // StepError for an infeasible step. With `keepWithin` > 0, a step whose swing begins within that
  // many samples after `now` is kept as well (`steps` then follow it).
  bool replaceSteps(int now, std::span<const RelativeStep> steps, int keepWithin = 0);
  // The steps whose swing has begun by sample k (footprints 1 … n; footprint 0 is where the
  // support foot stood at the start).
  int stepsBegun(int k) const;

  bool planned() const { return schedule_ != nullptr; }
  int length() const { return schedule_ ? schedule_->length() : 0; }
  const GaitSchedule& schedule() const { return *schedule_; }
  const WalkParameters& parameters() const { return parameters_; }
  const PreviewController& previewController() const { return *preview_; }
  double groundHeight() const { return groundHeight_; }

  // Sample k of the walk (k clamped to the walk), computed if needed. Throws std::runtime_error
  // if an ankle reference is out of the legs' reach.
  const WalkSample& sample(int k);
  // The references that keep the robot standing as in q (no walk planned).
  void standing(const Eigen::VectorXd& q, WalkSample& out);

  const model::Model& model() const { return model_; }
  // Ankle frame placements of q, by forward kinematics.
  void ankles(const Eigen::VectorXd& q, Eigen::Isometry3d& right, Eigen::Isometry3d& left);
  static Eigen::Isometry3d ankleTransform(const AnklePose& pose);

 private:
  struct Pass;
  void allocate(int length);
  void computeCom(int pass, int k);
  void computeZmp(int pass, int k);
  void replanFrom(int now);

  const model::Model& model_;
  model::Data data_;
  WholeBodyIk ik_;
  int rightAnkleFrame_, leftAnkleFrame_, rightSoleFrame_, leftSoleFrame_;
  WalkParameters parameters_;
  std::unique_ptr<PreviewController> preview_;
  std::unique_ptr<GaitSchedule> schedule_;
  std::vector<Pass> passes_;
  Eigen::VectorXd initialState_;
  double groundHeight_ = 0, initialComHeight_ = 0, comHeight_ = 0;
  Eigen::Vector2d initialCom_ = Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> zmpReferences_;   // of the schedule, per sample
  std::vector<double> referenceX_, referenceY_;  // the preview window of one step
  Eigen::VectorXd velocity_, acceleration_;
  WalkSample sample_;
};

}  // namespace sot::pattern_generator
