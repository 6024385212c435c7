#include <sot/core/task/stack_of_tasks.hh>

#include <sot/graph/engine.hh>
#include <sot/graph/value_text.hh>
#include <sot/solver/hierarchical_solver.hh>
#include <sot/solver/reference_solver.hh>
#include <sot/solver/solver_input_error.hh>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace sot::core {

StackOfTasks::StackOfTasks(const std::string& name)
    : graph::Entity(name),
      fast_(std::make_unique<solver::HierarchicalSolver>()),
      reference_(std::make_unique<solver::ReferenceSolver>()) {
  fast_->setReportsRates(false);  // nothing here reads them
  control.computeWith([this](graph::Vector& qdot, graph::Time t) { computeControl(qdot, t); })
      .dependsOn(damping, weight, weightCholesky);

  auto taskArg = std::vector<graph::ArgSpec>{{"TASK", graph::ArgKind::Entity}};
  addCommand("push", taskArg, "add a task at the lowest priority", [this](const graph::CommandArgs& args) {
    push(findTask(args.entity(0), "push"));
    return std::string();
  });
  addCommand("pop", {}, "remove the last pushed task (the lowest priority)", [this](const graph::CommandArgs&) {
    pop();
    return std::string();
  });
  addCommand("rm", taskArg, "remove a task", [this](const graph::CommandArgs& args) {
    remove(findTask(args.entity(0), "rm"));
    return std::string();
  });
  addCommand("up", taskArg, "raise a task by one priority level", [this](const graph::CommandArgs& args) {
    up(findTask(args.entity(0), "up"));
    return std::string();
  });
  addCommand("down", taskArg, "lower a task by one priority level", [this](const graph::CommandArgs& args) {
    down(findTask(args.entity(0), "down"));
    return std::string();
  });
  addCommand("clear", {}, "remove every task", [this](const graph::CommandArgs&) {
    clear();
    return std::string();
  });
  addCommand(
      "display", {}, "the stack, highest priority first, with each task's size and error norm",
      [this](const graph::CommandArgs&) { return displayText(); }, graph::Effect::Reads);
  addCommand(
      "status", {}, "whether the last control was computed, or which task made it fail",
      [this](const graph::CommandArgs&) { return statusText(); }, graph::Effect::Reads);
  addCommand("resize", {{"N", graph::ArgKind::Integer}}, "set the number of joints controlled",
             [this](const graph::CommandArgs& args) {
               const long n = args.integer(0);
               if (n < 0 || n > 100000)
                 throw graph::GraphError(args.where() + ": N must be in [0, 100000], got " + args.text(0));
               setDofCount(static_cast<int>(n));
               return std::string();
             });
  addCommand(
      "solver", {{"fast|reference", graph::ArgKind::Text, true}}, "print, or choose, the solver",
      [this](const graph::CommandArgs& args) {
        if (args.has(0)) {
          if (args.text(0) == "fast") {
            useSolver(SolverKind::Fast);
          } else if (args.text(0) == "reference") {
            useSolver(SolverKind::Reference);
          } else {
            throw graph::GraphError(args.where() + ": expected fast or reference, got '" + args.text(0) + "'");
          }
        }
        return std::string(solverKind_ == SolverKind::Fast ? "fast\n" : "reference\n");
      },
      graph::Effect::ReadsWithoutArgs);
}

StackOfTasks::~StackOfTasks() = default;

Task& StackOfTasks::findTask(graph::Entity& entity, const char* command) const {
  auto* task = dynamic_cast<Task*>(&entity);
  if (!task) {
    throw graph::GraphError(this->name() + "." + command + ": '" + entity.name() + "' is a " + entity.className() +
                            ", not a task");
  }
  return *task;
}

std::vector<Task*>::iterator StackOfTasks::position(Task& task, const char* command) {
  auto it = std::find(tasks_.begin(), tasks_.end(), &task);
  if (it == tasks_.end()) {
    throw graph::GraphError(this->name() + "." + command + ": task '" + task.name() + "' is not in the stack");
  }
  return it;
}

void StackOfTasks::push(Task& task) {
  if (std::find(tasks_.begin(), tasks_.end(), &task) != tasks_.end()) {
    throw graph::GraphError(this->name() + ".push: task '" + task.name() + "' is already in the stack");
  }
  // Width of a task's Jacobian when it can be computed now; -1 when it cannot (not plugged yet).
  const graph::Time now = inPool() ? engine().time() : 0;
  auto widthOf = [now](Task& t) -> Eigen::Index {
    try {
      const graph::Matrix& J = t.jacobian(now);
      return J.rows() > 0 ? J.cols() : -1;
    } catch (const std::exception&) {
      return -1;
    }
  };
  const Eigen::Index width = widthOf(task);
  if (width >= 0) {
    Eigen::Index expected = dofCount_ > 0 ? dofCount_ : -1;
    for (std::size_t i = 0; expected < 0 && i < tasks_.size(); ++i) expected = widthOf(*tasks_[i]);
    if (expected >= 0 && width != expected) {
      throw graph::GraphError(this->name() + ".push: task '" + task.name() + "' has a Jacobian of " +
                              std::to_string(width) + " columns, the stack controls " + std::to_string(expected) +
                              " joints");
    }
  }
  tasks_.push_back(&task);
  attach(task);
}

void StackOfTasks::attach(Task& task) {
  control.addDependencyOn(task.task);
  control.addDependencyOn(task.jacobian);
}

void StackOfTasks::detach(Task& task) {
  control.removeDependencyOn(task.task);
  control.removeDependencyOn(task.jacobian);
}

void StackOfTasks::pop() {
  if (tasks_.empty()) throw graph::GraphError(this->name() + ".pop: the stack is empty");
  detach(*tasks_.back());
  tasks_.pop_back();
}

void StackOfTasks::remove(Task& task) {
  auto it = position(task, "rm");
  detach(task);
  tasks_.erase(it);
}

void StackOfTasks::up(Task& task) {
  auto it = position(task, "up");
  if (it == tasks_.begin())
    throw graph::GraphError(this->name() + ".up: task '" + task.name() + "' already has the highest priority");
  std::iter_swap(it, it - 1);
  control.invalidate();
}

void StackOfTasks::down(Task& task) {
  auto it = position(task, "down");
  if (it + 1 == tasks_.end()) {
    throw graph::GraphError(this->name() + ".down: task '" + task.name() + "' already has the lowest priority");
  }
  std::iter_swap(it, it + 1);
  control.invalidate();
}

void StackOfTasks::clear() {
  for (Task* task : tasks_) detach(*task);
  tasks_.clear();
  control.invalidate();
}

void StackOfTasks::setDofCount(int n) {
  dofCount_ = n;
  dofCountFixed_ = n > 0;
  control.invalidate();
}

void StackOfTasks::useSolver(SolverKind kind) {
  solverKind_ = kind;
  reservedDofs_ = -1;
  control.invalidate();
}

void StackOfTasks::fail(graph::Vector& qdot, graph::Time t, const std::string& what) {
  qdot.setZero(dofCount_);
  failure_ = what;
  failureTime_ = t;
  ++failedTicks_;
}

void StackOfTasks::computeControl(graph::Vector& qdot, graph::Time t) {
  levels_.clear();
  taskOfLevel_.clear();
  int maxRows = 0;
  for (std::size_t i = 0; i < tasks_.size(); ++i) {
    Task& task = *tasks_[i];
    const graph::Matrix* J = nullptr;
    const graph::Vector* rate = nullptr;
    try {
      J = &task.jacobian(t);
      rate = &task.task(t);
    } catch (const std::exception& e) {
      return fail(qdot, t, "task '" + task.name() + "': " + e.what());
    }
    if (J->rows() != rate->size()) {
      return fail(qdot, t,
                  "task '" + task.name() + "': its Jacobian has " + std::to_string(J->rows()) + " rows, its error " +
                      std::to_string(rate->size()));
    }
    if (J->rows() == 0) continue;
    if (dofCount_ == 0 && !dofCountFixed_) dofCount_ = static_cast<int>(J->cols());
    if (J->cols() != dofCount_) {
      return fail(qdot, t,
                  "task '" + task.name() + "': its Jacobian has " + std::to_string(J->cols()) +
                      " columns, the stack controls " + std::to_string(dofCount_) + " joints");
    }
    levels_.push_back(solver::TaskLevel{*J, *rate});
    taskOfLevel_.push_back(static_cast<int>(i));
    maxRows = std::max(maxRows, static_cast<int>(J->rows()));
  }
  double lambda = 0;
  const graph::Matrix* W = nullptr;
  const graph::Matrix* U = nullptr;
  try {
    lambda = damping(t);
    U = &weightCholesky(t);
    if (U->size() == 0) {
      U = nullptr;
      W = &weight(t);
    }
  } catch (const std::exception& e) {
    return fail(qdot, t, e.what());
  }
  const int levelCount = static_cast<int>(levels_.size());
  if (reservedDofs_ != dofCount_ || maxRows > reservedRows_ || levelCount > reservedLevels_) {
    reservedDofs_ = dofCount_;
    reservedRows_ = std::max(maxRows, reservedRows_);
    reservedLevels_ = std::max(levelCount, reservedLevels_);
    fast_->reserve(dofCount_, reservedRows_, reservedLevels_);
    reference_->reserve(dofCount_, reservedRows_, reservedLevels_);
  }
  try {
    if (U && solverKind_ == SolverKind::Fast) {
      qdot = fast_->solveFactored(levels_, lambda, *U);
    } else if (U) {
      // The reference solver takes W itself: U Uᵀ (this path is for checking, not for speed).
      const graph::Matrix upper = U->triangularView<Eigen::Upper>();
      referenceWeight_.noalias() = upper * upper.transpose();
      qdot = reference_->solve(levels_, lambda, &referenceWeight_);
    } else {
      const graph::Matrix* weightOrNull = W->size() > 0 ? W : nullptr;
      qdot = solverKind_ == SolverKind::Fast ? fast_->solve(levels_, lambda, weightOrNull)
                                             : reference_->solve(levels_, lambda, weightOrNull);
    }
  } catch (const solver::SolverInputError& e) {
    const int level = e.level();
    const std::string where = level >= 0 && level < levelCount
                                  ? "task '" + tasks_[taskOfLevel_[level]]->name() + "'"
                                  : std::string(lambda < 0 || !std::isfinite(lambda) ? "damping" : "weight");
    return fail(qdot, t, where + ": " + e.what());
  }
  failure_.clear();
}

std::string StackOfTasks::displayText() const {
  std::string text = this->name() + ": " + std::to_string(tasks_.size()) + (tasks_.size() == 1 ? " task" : " tasks") +
                     ", highest priority first (" + std::to_string(dofCount_) + " joints, " +
                     (solverKind_ == SolverKind::Fast ? "fast" : "reference") + " solver)\n";
  for (std::size_t i = 0; i < tasks_.size(); ++i) {
    const Task& task = *tasks_[i];
    text += "  " + std::to_string(i + 1) + ". " + task.name();
    if (task.error.lastComputed() == std::numeric_limits<graph::Time>::min()) {
      text += ": not computed yet\n";
    } else {
      const graph::Vector& e = task.error.cached();
      char norm[32];
      std::snprintf(norm, sizeof norm, "%.6g", e.norm());
      text += ": " + std::to_string(e.size()) + " rows, |e| = " + norm + "\n";
    }
  }
  return text;
}

std::string StackOfTasks::statusText() const {
  if (control.lastComputed() == std::numeric_limits<graph::Time>::min()) return "control not computed yet\n";
  std::string text;
  if (failure_.empty()) {
    text = "ok at tick " + std::to_string(control.lastComputed()) + "\n";
  } else {
    text = "failed at tick " + std::to_string(failureTime_) + ", control = 0: " + failure_ + "\n";
  }
  if (failedTicks_ > 0) text += std::to_string(failedTicks_) + " failed computations so far\n";
  return text;
}

std::vector<const graph::Entity*> StackOfTasks::stackedTasks() const { return {tasks_.begin(), tasks_.end()}; }

void StackOfTasks::onEntityDestroyed(graph::Entity& dying) {
  auto it = std::find(tasks_.begin(), tasks_.end(), &dying);
  if (it != tasks_.end()) {
    tasks_.erase(it);
    control.invalidate();
  }
  graph::Entity::onEntityDestroyed(dying);
}

}  // namespace sot::core
