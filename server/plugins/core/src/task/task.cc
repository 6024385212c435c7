#include <sot/core/task/task.hh>
#include <sot/solver/copy_rows.hh>

#include <algorithm>

namespace sot::core {

Task::Task(const std::string& name) : graph::Entity(name) {
  error.computeWith([this](graph::Vector& e, graph::Time t) {
    Eigen::Index rows = 0;
    for (Feature* f : features_) rows += f->error(t).size();
    e.resize(rows);
    Eigen::Index row = 0;
    for (Feature* f : features_) {
      const graph::Vector& fe = f->error(t);
      e.segment(row, fe.size()) = fe;
      row += fe.size();
    }
  });
  jacobian.computeWith([this](graph::Matrix& J, graph::Time t) {
    Eigen::Index rows = 0;
    Eigen::Index cols = -1;
    const Feature* first = nullptr;
    for (Feature* f : features_) {
      const graph::Matrix& fj = f->jacobian(t);
      const auto errorRows = f->error(t).size();
      if (fj.rows() != errorRows) {
        throw graph::GraphError(this->name() + ".jacobian: feature '" + f->name() + "' has an error of " +
                                std::to_string(errorRows) + " rows but a Jacobian of " + std::to_string(fj.rows()));
      }
      if (cols >= 0 && fj.cols() != cols) {
        throw graph::GraphError(this->name() + ".jacobian: feature '" + f->name() + "' has a Jacobian of " +
                                std::to_string(fj.cols()) + " columns, '" + first->name() + "' of " +
                                std::to_string(cols));
      }
      if (cols < 0) {
        cols = fj.cols();
        first = f;
      }
      rows += fj.rows();
    }
    J.resize(rows, std::max<Eigen::Index>(cols, 0));
    Eigen::Index row = 0;
    for (Feature* f : features_) {
      const graph::Matrix& fj = f->jacobian(t);
      solver::copyRows(fj, 0, J, row, fj.rows());
      row += fj.rows();
    }
  });
  task.computeWith([this](graph::Vector& rate, graph::Time t) { rate = -controlGain(t) * error(t); })
      .dependsOn(controlGain, error);

  addCommand(
      "add", {{"FEATURE", graph::ArgKind::Entity}}, "add a feature at the end of the task",
      [this](const graph::CommandArgs& args) {
        graph::Entity& e = args.entity(0);
        auto* feature = dynamic_cast<Feature*>(&e);
        if (!feature)
          throw graph::GraphError(args.where() + ": '" + e.name() + "' is a " + e.className() + ", not a feature");
        addFeature(*feature);
        return std::string();
      });
  addCommand(
      "remove", {{"FEATURE", graph::ArgKind::Entity}}, "remove a feature from the task",
      [this](const graph::CommandArgs& args) {
        graph::Entity& e = args.entity(0);
        auto* feature = dynamic_cast<Feature*>(&e);
        if (!feature)
          throw graph::GraphError(args.where() + ": '" + e.name() + "' is a " + e.className() + ", not a feature");
        removeFeature(*feature);
        return std::string();
      });
  addCommand("clear", {}, "remove every feature", [this](const graph::CommandArgs&) {
    clearFeatures();
    return std::string();
  });
  addCommand(
      "list", {}, "the features, in order",
      [this](const graph::CommandArgs&) {
        std::string text;
        for (const Feature* f : features_) text += f->name() + "\n";
        return text;
      },
      graph::Effect::Describes);
}

void Task::addFeature(Feature& feature) {
  if (std::find(features_.begin(), features_.end(), &feature) != features_.end()) {
    throw graph::GraphError(this->name() + ".add: feature '" + feature.name() + "' is already in the task");
  }
  features_.push_back(&feature);
  error.addDependencyOn(feature.error);
  jacobian.addDependencyOn(feature.jacobian);
  jacobian.addDependencyOn(feature.error);
}

void Task::detach(Feature& feature) {
  error.removeDependencyOn(feature.error);
  jacobian.removeDependencyOn(feature.jacobian);
  jacobian.removeDependencyOn(feature.error);
}

void Task::removeFeature(Feature& feature) {
  auto it = std::find(features_.begin(), features_.end(), &feature);
  if (it == features_.end())
    throw graph::GraphError(this->name() + ".remove: feature '" + feature.name() + "' is not in the task");
  detach(feature);
  features_.erase(it);
}

void Task::clearFeatures() {
  for (Feature* f : features_) detach(*f);
  features_.clear();
  error.invalidate();
  jacobian.invalidate();
}

std::vector<const graph::Entity*> Task::usedEntities() const { return {features_.begin(), features_.end()}; }

void Task::onEntityDestroyed(graph::Entity& dying) {
  auto it = std::find(features_.begin(), features_.end(), &dying);
  if (it != features_.end()) {
    // Its signals unlink themselves when it is destroyed.
    features_.erase(it);
    error.invalidate();
    jacobian.invalidate();
  }
  graph::Entity::onEntityDestroyed(dying);
}

}  // namespace sot::core
