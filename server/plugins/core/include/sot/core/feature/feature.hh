// Feature: the base of every feature (paper §III-B.4). It provides the error e = s − s* (eq. 5)
// and the Jacobian L·M·Jq, both restricted to the rows chosen by `selec`. The desired value s*
// is the value of the feature named by `sdes` (none: s* = 0).
//
// A derived class computes the full error and Jacobian and declares what they depend on.
#pragma once

#include <sot/graph/entity.hh>

#include <string>

namespace sot::core {

class Feature : public graph::Entity {
 public:
  explicit Feature(const std::string& name);
  Category category() const override { return {"feature", "darkgreen"}; }

  // The value s of this feature, as read by a feature that names this one as its `sdes`.
  // Features whose value is not a vector (6D poses) throw; they have their own accessor.
  virtual const graph::Vector& value(graph::Time t);

  void onEntityDestroyed(graph::Entity& dying) override;

  graph::Input<graph::EntityRef> sdes{this, "sdes", "the desired feature: its value is s* (none: s* = 0)",
                                      graph::EntityRef{}};
  graph::Input<graph::Flags> selec{this, "selec", "rows of the feature to keep (default all)", graph::Flags::all()};
  graph::Output<graph::Vector> error{this, "error", "s - s*, selected rows"};
  graph::Output<graph::Matrix> jacobian{this, "jacobian", "L·M·Jq, selected rows"};

 protected:
  virtual void computeError(graph::Vector& fullError, graph::Time t) = 0;
  virtual void computeJacobian(graph::Matrix& fullJacobian, graph::Time t) = 0;

  // The desired feature (nullptr for none), with `error` and `jacobian` kept dependent on it
  // so that changing its value invalidates them.
  Feature* desiredFeature(graph::Time t);
  // The desired feature's vector value, or nullptr for none.
  const graph::Vector* desiredValue(graph::Time t);
  // Throws "NAME.error: s has A rows, s* (from D) has B" when the sizes differ.
  void checkDesiredSize(Eigen::Index valueSize, Eigen::Index desiredSize) const;

 private:
  graph::Vector fullError_;
  graph::Matrix fullJacobian_;
  Feature* trackedDesired_ = nullptr;
};

}  // namespace sot::core
