#include <sot/core/task/gain_adaptive.hh>

#include <sot/graph/value_text.hh>

#include <cmath>

namespace sot::core {

GainAdaptive::GainAdaptive(const std::string& name) : Entity(name) {
  gain.computeWith([this](double& g, Time t) {
        g = (gainAtZero_ - gainAtInfinity_) * std::exp(-slope_ * error(t).norm()) + gainAtInfinity_;
      })
      .dependsOn(error);
  addCommand("set", {{"λ0", ArgKind::Number}, {"λ∞", ArgKind::Number}, {"SLOPE", ArgKind::Number}},
             "λ(e) = (λ0 − λ∞)·exp(−SLOPE·‖e‖) + λ∞", [this](const CommandArgs& args) {
               set(args.number(0), args.number(1), args.number(2));
               return std::string();
             });
  addCommand("params", {}, "print λ0 λ∞ slope", [this](const CommandArgs&) {
    return formatNumber(gainAtZero_) + " " + formatNumber(gainAtInfinity_) + " " + formatNumber(slope_) + "\n";
  });
}

void GainAdaptive::set(double gainAtZero, double gainAtInfinity, double slope) {
  if (!(gainAtZero >= 0) || !(gainAtInfinity >= 0) || !(slope >= 0)) {
    throw GraphError(this->name() + ".set: λ0, λ∞ and the slope must be ≥ 0, got " + formatNumber(gainAtZero) + " " +
                     formatNumber(gainAtInfinity) + " " + formatNumber(slope));
  }
  gainAtZero_ = gainAtZero;
  gainAtInfinity_ = gainAtInfinity;
  slope_ = slope;
  gain.invalidate();
}

}  // namespace sot::core
