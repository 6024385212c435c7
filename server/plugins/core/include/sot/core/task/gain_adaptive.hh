// GainAdaptive: a gain that grows as the error shrinks, λ(e) = (λ0 − λ∞)·exp(−slope·‖e‖) + λ∞,
// so that large errors are corrected gently and small ones quickly. Plug `gain` into a task's
// controlGain and the task's error into `error`.
#pragma once

#include <sot/graph/entity.hh>

namespace sot::core {

class GainAdaptive : public graph::Entity {
 public:
  explicit GainAdaptive(const std::string& name);
  // λ0 the gain at e = 0, λ∞ the gain for large errors, slope ≥ 0.
  void set(double gainAtZero, double gainAtInfinity, double slope);

  graph::Input<graph::Vector> error{this, "error", "the error e of the task"};
  graph::Output<double> gain{this, "gain", "λ(e)"};

 private:
  double gainAtZero_ = 1;
  double gainAtInfinity_ = 1;
  double slope_ = 0;
};

}  // namespace sot::core
