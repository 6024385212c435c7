#include <sot/pattern_generator/preview_controller.hh>

#include <cmath>
#include <stdexcept>

namespace sot::pattern_generator {

PreviewController::PreviewController(const Parameters& parameters) : parameters_(parameters) {
  const double T = parameters.samplingPeriod;
  if (!(T > 0) || !(parameters.comHeight > 0) || parameters.previewSteps < 1 || !(parameters.inputWeight > 0)) {
    throw std::invalid_argument(
        "preview control needs a positive sampling period, CoM height, horizon and input weight");
  }
  transition_ << 1, T, T * T / 2, 0, 1, T, 0, 0, 1;
  input_ << T * T * T / 6, T * T / 2, T;
  output_ << 1, 0, -parameters.comHeight / parameters.gravity;

  const Eigen::Matrix4d A = augmentedTransition();
  const Eigen::Vector4d b = augmentedInput();
  Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
  Q(0, 0) = parameters.trackingWeight;
  const double R = parameters.inputWeight;
  Eigen::Matrix4d P = Q;
  for (riccatiIterations_ = 1; riccatiIterations_ <= 100000; ++riccatiIterations_) {
    const Eigen::Vector4d Pb = P * b;
    const Eigen::Matrix4d next =
        A.transpose() * P * A - (A.transpose() * Pb) * (Pb.transpose() * A) / (R + b.dot(Pb)) + Q;
    const double change = (next - P).cwiseAbs().maxCoeff();
    P = next;
    if (change <= 1e-13 * P.cwiseAbs().maxCoeff()) break;
  }
  riccati_ = P;

  const Eigen::Vector4d Pb = P * b;
  const double denominator = R + b.dot(Pb);
  const Eigen::RowVector4d gain = Pb.transpose() * A / denominator;  // on the augmented state
  integralGain_ = gain(0);
  stateGain_ = gain.tail<3>();
  // The augmented state is [error; Δx]; the gains on the plain state follow from Δx = x_k − x_{k−1}
  // once the integral of the error is kept separately (errorSum), as in Katayama's form.
  const Eigen::Matrix4d closedLoop = A - b * gain;
  Eigen::Vector4d X = -closedLoop.transpose() * P * Eigen::Vector4d::UnitX();
  previewGains_.resize(parameters.previewSteps);
  previewGains_[0] = -integralGain_;
  for (int j = 1; j < parameters.previewSteps; ++j) {
    previewGains_[j] = b.dot(X) / denominator;
    X = closedLoop.transpose() * X;
  }
  // The reference is held beyond the horizon: the last gain takes the truncated tail, so a robot
  // standing still anywhere stays still (the gains then sum to −Gx(0) exactly).
  for (int j = 0; j < 100000; ++j) {
    const double g = b.dot(X) / denominator;
    previewGains_.back() += g;
    X = closedLoop.transpose() * X;
    if (std::abs(g) < 1e-15 * std::abs(previewGains_.front())) break;
  }
}

Eigen::Matrix4d PreviewController::augmentedTransition() const {
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  A(0, 0) = 1;
  A.block<1, 3>(0, 1) = output_ * transition_;
  A.block<3, 3>(1, 1) = transition_;
  return A;
}

Eigen::Vector4d PreviewController::augmentedInput() const {
  Eigen::Vector4d b;
  b(0) = output_.dot(input_);
  b.tail<3>() = input_;
  return b;
}

}  // namespace sot::pattern_generator
