// Task: features stacked into one task (eq. 10) and its control law ė* = −λ·e (paper §III-B.5).
//
//   error    = [e_1; e_2; ...] of the added features, in the order they were added
//   jacobian = [J_1; J_2; ...]
//   task     = −controlGain · error
#pragma once

#include <sot/core/feature/feature.hh>

#include <vector>

namespace sot::core {

class Task : public graph::Entity {
 public:
  explicit Task(const std::string& name);
  Category category() const override { return {"task", "blue"}; }

  // Throws, and changes nothing, for a feature already in the task.
  void addFeature(Feature& feature);
  // Throws, and changes nothing, for a feature not in the task.
  void removeFeature(Feature& feature);
  void clearFeatures();
  const std::vector<Feature*>& features() const { return features_; }

  std::vector<const graph::Entity*> usedEntities() const override;
  void onEntityDestroyed(graph::Entity& dying) override;

  graph::Input<double> controlGain{this, "controlGain", "the gain λ of ė* = −λ·e", 1.0};
  graph::Output<graph::Vector> error{this, "error", "the features' errors, stacked (eq. 10)"};
  graph::Output<graph::Matrix> jacobian{this, "jacobian", "the features' Jacobians, stacked"};
  graph::Output<graph::Vector> task{this, "task", "the desired error rate −λ·e"};

 private:
  void detach(Feature& feature);
  std::vector<Feature*> features_;
};

}  // namespace sot::core
