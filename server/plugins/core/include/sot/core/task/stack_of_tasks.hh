// SOT: the stack of tasks (paper §III-B.6). Its `control` is q̇ of eq. 8–9 (eq. 12 with a
// weight) for the tasks in priority order, computed by sot::solver::HierarchicalSolver (or the
// ReferenceSolver after `solver reference`).
//
// `push` adds a task at the lowest priority; `pop` removes the last pushed one. A tick whose
// inputs are unusable (NaN, a Jacobian of the wrong width, a feature that fails) gives
// control = 0 and records which task failed (`status`); the graph is left as it is.
#pragma once

#include <sot/core/task/task.hh>

#include <memory>
#include <string>
#include <vector>

namespace sot::solver {
class HierarchicalSolver;
class ReferenceSolver;
struct TaskLevel;
}  // namespace sot::solver

namespace sot::core {

class StackOfTasks : public graph::Entity {
 public:
  enum class SolverKind { Fast, Reference };

  explicit StackOfTasks(const std::string& name);
  ~StackOfTasks() override;
  Category category() const override { return {"solver", "red"}; }

  // Each throws, and leaves the stack unchanged, on a task already in the stack (push), a
  // task not in it (rm, up, down), an empty stack (pop), or a task whose Jacobian is known
  // to have the wrong width (push).
  void push(Task& task);
  void pop();
  void remove(Task& task);
  void up(Task& task);
  void down(Task& task);
  void clear();
  const std::vector<Task*>& tasks() const { return tasks_; }

  // The number n of joints controlled; 0 until set or taken from the first task's Jacobian.
  int dofCount() const { return dofCount_; }
  void setDofCount(int n);
  void useSolver(SolverKind kind);
  SolverKind solverKind() const { return solverKind_; }

  // Empty when the last computation of `control` succeeded; otherwise what went wrong.
  const std::string& failure() const { return failure_; }
  std::string displayText() const;
  std::string statusText() const;

  std::vector<const graph::Entity*> stackedTasks() const override;
  void onEntityDestroyed(graph::Entity& dying) override;

  graph::Input<double> damping{this, "damping", "damping λ of the pseudo-inverses", 0.0};
  graph::Input<graph::Matrix> weight{this, "weight", "n×n weight W of eq. 12 (empty: the identity)", graph::Matrix()};
  graph::Input<graph::Matrix> weightCholesky{
      this, "weightCholesky",
      "optional: W's upper factor U, W = U.U' (dyn.inertiaCholesky for W = A); given, it is used instead of weight, "
      "which is not factored again here",
      graph::Matrix()};
  graph::Output<graph::Vector> control{this, "control", "the joint velocities q̇"};

 private:
  void computeControl(graph::Vector& qdot, graph::Time t);
  void fail(graph::Vector& qdot, graph::Time t, const std::string& what);
  Task& findTask(graph::Entity& entity, const char* command) const;
  std::vector<Task*>::iterator position(Task& task, const char* command);
  void attach(Task& task);
  void detach(Task& task);

  std::vector<Task*> tasks_;
  int dofCount_ = 0;
  bool dofCountFixed_ = false;
  SolverKind solverKind_ = SolverKind::Fast;
  std::unique_ptr<solver::HierarchicalSolver> fast_;
  std::unique_ptr<solver::ReferenceSolver> reference_;
  graph::Matrix referenceWeight_;  // U Uᵀ for the reference solver, given weightCholesky
  std::vector<solver::TaskLevel> levels_;
  std::vector<int> taskOfLevel_;
  int reservedDofs_ = -1;
  int reservedRows_ = 0;
  int reservedLevels_ = 0;
  std::string failure_;
  graph::Time failureTime_ = 0;
  long failedTicks_ = 0;
};

}  // namespace sot::core
