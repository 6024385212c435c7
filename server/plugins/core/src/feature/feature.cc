#include <sot/core/feature/feature.hh>
#include <sot/core/feature/row_selection.hh>

namespace sot::core {

Feature::Feature(const std::string& name) : graph::Entity(name) {
  error
      .computeWith([this](graph::Vector& e, graph::Time t) {
        computeError(fullError_, t);
        selectRows(fullError_, selec(t), e);
      })
      .dependsOn(selec, sdes);
  jacobian
      .computeWith([this](graph::Matrix& J, graph::Time t) {
        computeJacobian(fullJacobian_, t);
        selectRows(fullJacobian_, selec(t), J);
      })
      .dependsOn(selec, sdes);
}

const graph::Vector& Feature::value(graph::Time) {
  throw graph::GraphError(this->name() + " (" + className() + ") has no vector value to serve as a desired feature");
}

Feature* Feature::desiredFeature(graph::Time t) {
  graph::Entity* target = sdes(t).entity;
  auto* desired = dynamic_cast<Feature*>(target);
  if (target && !desired) {
    throw graph::GraphError(this->name() + ".sdes: '" + target->name() + "' is a " + target->className() +
                            ", not a feature");
  }
  if (desired != trackedDesired_) {
    if (trackedDesired_) {
      error.removeDependencyOn(trackedDesired_->error);
      jacobian.removeDependencyOn(trackedDesired_->error);
    }
    // Its error depends on every signal of its value: through it, a change reaches this feature.
    if (desired && desired != this) {
      error.addDependencyOn(desired->error);
      jacobian.addDependencyOn(desired->error);
    }
    trackedDesired_ = desired == this ? nullptr : desired;
  }
  return desired;
}

const graph::Vector* Feature::desiredValue(graph::Time t) {
  Feature* desired = desiredFeature(t);
  return desired ? &desired->value(t) : nullptr;
}

void Feature::checkDesiredSize(Eigen::Index valueSize, Eigen::Index desiredSize) const {
  if (valueSize == desiredSize) return;
  const graph::Entity* desired = trackedDesired_;
  throw graph::GraphError(this->name() + ".error: s has " + std::to_string(valueSize) + " rows, s* (from " +
                          (desired ? desired->name() : std::string("sdes")) + ") has " + std::to_string(desiredSize));
}

void Feature::onEntityDestroyed(graph::Entity& dying) {
  // Its signals unlink themselves when it is destroyed; only forget the pointer here.
  if (&dying == trackedDesired_) trackedDesired_ = nullptr;
  graph::Entity::onEntityDestroyed(dying);
}

}  // namespace sot::core
