#include <sot/pattern_generator/walk_generator.hh>

#include <sot/model/center_of_mass.hh>
#include <sot/model/forward_kinematics.hh>
#include <sot/model/zmp.hh>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sot::pattern_generator {

struct WalkGenerator::Pass {
  std::vector<PreviewController::AxisState> x, y;
  std::vector<Eigen::Vector3d> com, comVelocity, zmp;
  std::vector<Eigen::VectorXd> q;
  int comDone = 0, zmpDone = 0;  // samples computed
};

namespace {

double yawOf(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

AnklePose poseOf(const Eigen::Isometry3d& placement) { return {placement.translation(), yawOf(placement.linear())}; }

}  // namespace

WalkGenerator::WalkGenerator(const model::Model& model)
    : model_(model),
      data_(model),
      ik_(model),
      rightAnkleFrame_(model.frameIndex("RLEG_LINK5")),
      leftAnkleFrame_(model.frameIndex("LLEG_LINK5")),
      rightSoleFrame_(model.frameIndex("RLEG_SOLE")),
      leftSoleFrame_(model.frameIndex("LLEG_SOLE")),
      velocity_(model.nv),
      acceleration_(model.nv) {
  sample_.q.resize(model.nq);
}

WalkGenerator::~WalkGenerator() = default;

Eigen::Isometry3d WalkGenerator::ankleTransform(const AnklePose& pose) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = pose.position;
  return T;
}

void WalkGenerator::ankles(const Eigen::VectorXd& q, Eigen::Isometry3d& right, Eigen::Isometry3d& left) {
  model::forwardKinematics(model_, data_, q);
  right = data_.framePlacements[rightAnkleFrame_];
  left = data_.framePlacements[leftAnkleFrame_];
}

void WalkGenerator::standing(const Eigen::VectorXd& q, WalkSample& out) {
  model::forwardKinematics(model_, data_, q);
  out.com = model::centerOfMass(model_, data_);
  out.comVelocity.setZero();
  const double ground = 0.5 * (data_.framePlacements[rightSoleFrame_].translation().z() +
                               data_.framePlacements[leftSoleFrame_].translation().z());
  out.zmpReference << out.com.x(), out.com.y(), ground;
  out.zmpPlan = out.zmpReference;
  out.right = poseOf(data_.framePlacements[rightAnkleFrame_]);
  out.left = poseOf(data_.framePlacements[leftAnkleFrame_]);
  out.waistYaw = q[5];
  out.q = q;
  out.phase = ContactPhase::Double;
}

void WalkGenerator::start(const Eigen::VectorXd& q0, std::span<const RelativeStep> steps,
                          const WalkParameters& parameters) {
  model_.checkStateSize(q0.size(), "the robot state");
  if (parameters.zmpCorrectionPasses < 0 || parameters.zmpCorrectionPasses > 4) {
    throw std::invalid_argument("ZMP correction passes: expected 0 to 4, got " +
                                std::to_string(parameters.zmpCorrectionPasses));
  }
  WalkSample now;
  standing(q0, now);
  const Eigen::Vector3d waistGround(q0[0], q0[1], q0[5]);
  const Footprint right{Foot::Right, now.right.position.head<2>(), now.right.yaw};
  const Footprint left{Foot::Left, now.left.position.head<2>(), now.left.yaw};
  std::vector<Footprint> prints = planFootprints(waistGround, right, left, steps, parameters.limits);
  if (prints.size() < 2) throw StepError("no step to make: give the support foot and at least one step");

  const double ground = now.zmpReference.z();
  const double comHeight = parameters.comHeight > 0 ? parameters.comHeight : now.com.z() - ground;
  PreviewController::Parameters preview;
  preview.samplingPeriod = parameters.timing.samplingPeriod;
  preview.comHeight = comHeight;
  preview.previewSteps = std::max(1, static_cast<int>(std::lround(parameters.previewTime / preview.samplingPeriod)));
  const bool samePreview = preview_ && preview_->parameters().samplingPeriod == preview.samplingPeriod &&
                           preview_->parameters().comHeight == preview.comHeight &&
                           preview_->parameters().previewSteps == preview.previewSteps;
  if (!samePreview) preview_ = std::make_unique<PreviewController>(preview);

  parameters_ = parameters;
  groundHeight_ = ground;
  comHeight_ = comHeight;
  initialComHeight_ = now.com.z() - ground;
  initialCom_ = now.com.head<2>();
  initialState_ = q0;
  schedule_ = std::make_unique<GaitSchedule>(parameters.timing, now.right, now.left, initialCom_, std::move(prints),
                                             parameters.limits.nominalWidth);
  ik_.setPosture(q0);
  referenceX_.resize(preview.previewSteps + 1);
  referenceY_.resize(preview.previewSteps + 1);
  passes_.assign(parameters.zmpCorrectionPasses + 1, Pass{});
  replanFrom(-1);
}

void WalkGenerator::addSteps(int now, std::span<const RelativeStep> steps) {
  if (!planned() || now >= length() - 1) throw StepError("not walking: start a walk with :stepseq");
  std::vector<Footprint> prints = schedule_->plannedFootprints();
  const std::size_t firstNew = prints.size();
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const std::string why = stepInfeasibility(steps[i], prints.back().foot, parameters_.limits);
    if (!why.empty()) throw StepError("added step " + std::to_string(i + 1) + " refused: " + why);
    prints.push_back(footprintAfter(prints.back(), steps[i]));
  }
  auto next = std::make_unique<GaitSchedule>(parameters_.timing, schedule_->initialAnkle(Foot::Right),
                                             schedule_->initialAnkle(Foot::Left), initialCom_, std::move(prints),
                                             parameters_.limits.nominalWidth);
  if (next->swingBegin(static_cast<int>(firstNew)) <= now) {
    throw StepError("too late to add a step: the walk is already closing (wait until it stops)");
  }
  schedule_ = std::move(next);
  replanFrom(now);
}

bool WalkGenerator::stop(int now) {
  if (!planned() || !schedule_->stopAfter(now)) return false;
  replanFrom(now);
  return true;
}

int WalkGenerator::stepsBegun(int k) const {
  int begun = 0;
  while (begun < schedule_->stepCount() && schedule_->swingBegin(begun + 1) <= k) ++begun;
  return begun;
}

bool WalkGenerator::replaceSteps(int now, std::span<const RelativeStep> steps, int keepWithin) {
  if (!planned() || now >= length() - 1) throw StepError("not walking: start a walk with :stepseq");
  const int kept = stepsBegun(now + keepWithin);
  if (kept == schedule_->stepCount()) return false;
  std::vector<Footprint> prints = schedule_->footprints();
  prints.resize(kept + 1);
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const std::string why = stepInfeasibility(steps[i], prints.back().foot, parameters_.limits);
    if (!why.empty()) throw StepError("step " + std::to_string(i + 1) + " refused: " + why);
    prints.push_back(footprintAfter(prints.back(), steps[i]));
  }
  schedule_ = std::make_unique<GaitSchedule>(parameters_.timing, schedule_->initialAnkle(Foot::Right),
                                             schedule_->initialAnkle(Foot::Left), initialCom_, std::move(prints),
                                             parameters_.limits.nominalWidth);
  replanFrom(now);
  return true;
}

void WalkGenerator::replanFrom(int now) {
  const int L = schedule_->length();
  zmpReferences_.resize(L);
  // Samples up to `now` are kept, and the first one computed again looks from now - 1 on.
  for (int k = std::max(0, now - 1); k < L; ++k) zmpReferences_[k] = schedule_->zmpReference(k);
  for (Pass& pass : passes_) {
    pass.x.resize(L);
    pass.y.resize(L);
    pass.com.resize(L);
    pass.comVelocity.resize(L);
    pass.zmp.resize(L);
    const std::size_t old = pass.q.size();
    pass.q.resize(L);
    for (std::size_t k = old; k < pass.q.size(); ++k) pass.q[k].resize(model_.nq);
    pass.comDone = std::clamp(pass.comDone, 0, std::min(now + 1, L));
    pass.zmpDone = std::clamp(pass.zmpDone, 0, std::min(now + 1, L));
  }
}

void WalkGenerator::computeCom(int p, int k) {
  Pass& pass = passes_[p];
  const int L = schedule_->length();
  const int N = preview_->parameters().previewSteps;
  if (k == 0) {
    pass.x[0] = {};
    pass.y[0] = {};
    if (p == 0) {
      pass.x[0].x.x() = initialCom_.x();
      pass.y[0].x.x() = initialCom_.y();
    }
  } else {
    // The window of references the step from k − 1 looks at.
    if (p > 0) {
      Pass& previous = passes_[p - 1];
      const int needed = std::min(k - 1 + N, L - 1);
      while (previous.zmpDone <= needed) computeZmp(p - 1, previous.zmpDone);
    }
    for (int j = 0; j <= N; ++j) {
      const int i = std::min(k - 1 + j, L - 1);
      Eigen::Vector2d reference = zmpReferences_[i];
      if (p > 0) reference -= passes_[p - 1].zmp[i].head<2>();
      referenceX_[j] = reference.x();
      referenceY_[j] = reference.y();
    }
    pass.x[k] = pass.x[k - 1];
    pass.y[k] = pass.y[k - 1];
    preview_->step(pass.x[k], [this](int j) { return referenceX_[j]; });
    preview_->step(pass.y[k], [this](int j) { return referenceY_[j]; });
  }
  const int initialSamples = std::max(
      1, static_cast<int>(std::lround(parameters_.timing.initialDoubleSupport / parameters_.timing.samplingPeriod)));
  const double rise = quinticBlend(double(k) / initialSamples);
  pass.com[k] << pass.x[k].x.x(), pass.y[k].x.x(), 0;
  pass.comVelocity[k] << pass.x[k].x.y(), pass.y[k].x.y(), 0;
  if (p > 0) {
    Pass& previous = passes_[p - 1];
    while (previous.comDone <= k) computeCom(p - 1, previous.comDone);
    pass.com[k] += previous.com[k];
    pass.comVelocity[k] += previous.comVelocity[k];
  } else {
    pass.com[k].z() = groundHeight_ + initialComHeight_ + rise * (comHeight_ - initialComHeight_);
  }

  AnklePose right, left;
  schedule_->anklePoses(k, right, left);
  Eigen::VectorXd& q = pass.q[k];
  q = k == 0 ? initialState_ : pass.q[k - 1];
  // The waist moves with the CoM, nearly: a guess that usually leaves one Newton step to do.
  if (k > 0) q.head<3>() += pass.com[k] - pass.com[k - 1];
  const WholeBodyIk::Result result =
      ik_.solve(pass.com[k], 0.5 * (right.yaw + left.yaw), ankleTransform(right), ankleTransform(left), q);
  if (!result.reachable) {
    throw std::runtime_error("walk sample " + std::to_string(k) + " (" +
                             std::to_string(k * parameters_.timing.samplingPeriod) +
                             " s): an ankle reference is out of the legs' reach (CoM height " +
                             std::to_string(comHeight_) + " m too high?)");
  }
  pass.comDone = k + 1;
}

void WalkGenerator::computeZmp(int p, int k) {
  Pass& pass = passes_[p];
  const int L = schedule_->length();
  const int next = std::min(k + 1, L - 1);
  while (pass.comDone <= next) computeCom(p, pass.comDone);
  // The robot is at rest at both ends of the walk; central differences in between.
  if (k == 0 || k == L - 1) {
    velocity_.setZero();
    acceleration_.setZero();
  } else {
    const Eigen::VectorXd& before = pass.q[k - 1];
    const Eigen::VectorXd& after = pass.q[next];
    const double T = parameters_.timing.samplingPeriod;
    velocity_.noalias() = (after - before) / (2 * T);
    acceleration_.noalias() = (after - 2 * pass.q[k] + before) / (T * T);
  }
  pass.zmp[k] = model::zmp(model_, data_, pass.q[k], velocity_, acceleration_);
  pass.zmp[k].z() = groundHeight_;
  pass.zmpDone = k + 1;
}

const WalkSample& WalkGenerator::sample(int k) {
  if (!planned()) throw std::logic_error("no walk planned");
  k = std::clamp(k, 0, length() - 1);
  const int last = static_cast<int>(passes_.size()) - 1;
  Pass& pass = passes_[last];
  while (pass.zmpDone <= k) computeZmp(last, pass.zmpDone);
  sample_.com = pass.com[k];
  sample_.comVelocity = pass.comVelocity[k];
  sample_.zmpReference << zmpReferences_[k], groundHeight_;
  sample_.zmpPlan = pass.zmp[k];
  schedule_->anklePoses(k, sample_.right, sample_.left);
  sample_.q = pass.q[k];
  sample_.waistYaw = sample_.q[5];
  sample_.phase = schedule_->contactPhase(k);
  return sample_;
}

}  // namespace sot::pattern_generator
