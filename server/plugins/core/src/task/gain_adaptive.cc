#include <sot/core/task/gain_adaptive.hh>

#include <sot/graph/value_text.hh>

#include <cmath>

namespace sot::core {

GainAdaptive::GainAdaptive(const std::string& name) : graph::Entity(name) {
  gain.computeWith([this](double& g, graph::Time t) {
        g = (gainAtZero_ - gainAtInfinity_) * std::exp(-slope_ * error(t).norm()) + gainAtInfinity_;
      })
      .dependsOn(error);
  addCommand("set", {{"λ0", graph::ArgKind::Number}, {"λ∞", graph::ArgKind::Number}, {"SLOPE", graph::ArgKind::Number}},
             "λ(e) = (λ0 − λ∞)·exp(−SLOPE·‖e‖) + λ∞", [this](const graph::CommandArgs& args) {
               set(args.number(0), args.number(1), args.number(2));
               return std::string();
             });
  addCommand(
      "params", {}, "print λ0 λ∞ slope",
      [this](const graph::CommandArgs&) {
        return graph::formatNumber(gainAtZero_) + " " + graph::formatNumber(gainAtInfinity_) + " " +
               graph::formatNumber(slope_) + "\n";
      },
      graph::Effect::Reads);
}

void GainAdaptive::set(double gainAtZero, double gainAtInfinity, double slope) {
  if (!(gainAtZero >= 0) || !(gainAtInfinity >= 0) || !(slope >= 0)) {
    throw graph::GraphError(this->name() + ".set: λ0, λ∞ and the slope must be ≥ 0, got " +
                            graph::formatNumber(gainAtZero) + " " + graph::formatNumber(gainAtInfinity) + " " +
                            graph::formatNumber(slope));
  }
  gainAtZero_ = gainAtZero;
  gainAtInfinity_ = gainAtInfinity;
  slope_ = slope;
  gain.invalidate();
}

}  // namespace sot::core
