// Task, GainAdaptive and SOT, created by name from the sot-core plugin: the control against
// sot::solver::ReferenceSolver fed with the same stack, the stack commands, and bad input.
#include <sot/core/feature/feature_generic.hh>
#include <sot/core/task/gain_adaptive.hh>
#include <sot/core/task/stack_of_tasks.hh>
#include <sot/core/task/task.hh>
#include <sot/graph/engine.hh>
#include <sot/solver/reference_solver.hh>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace sot::core::test {
namespace {

graph::Matrix randomMatrix(int rows, int cols, std::mt19937& generator) {
  std::uniform_real_distribution<double> uniform(-1, 1);
  graph::Matrix m(rows, cols);
  for (int i = 0; i < m.size(); ++i) m.data()[i] = uniform(generator);
  return m;
}

std::string run(graph::Entity& e, const std::string& command, std::vector<std::string> args = {}) {
  return e.runCommand(command, args);
}

class StackOfTasksTest : public ::testing::Test {
 protected:
  void SetUp() override { engine.plugins().load("sot-core"); }

  template <class T> T& make(const std::string& className, const std::string& name) {
    auto* entity = dynamic_cast<T*>(&engine.pool().create(className, name));
    EXPECT_NE(entity, nullptr) << className;
    return *entity;
  }

  // A task of one FeatureGeneric with error e and Jacobian J.
  Task& makeTask(const std::string& name, const graph::Vector& e, const graph::Matrix& J, double gain) {
    auto& feature = make<FeatureGeneric>("FeatureGeneric", "f_" + name);
    feature.errorIN.set(e);
    feature.jacobianIN.set(J);
    auto& task = make<Task>("Task", name);
    run(task, "add", {feature.name()});
    task.controlGain.set(gain);
    return task;
  }

  std::vector<std::string> order(const StackOfTasks& sot) {
    std::vector<std::string> names;
    for (const Task* t : sot.tasks()) names.push_back(t->name());
    return names;
  }

  graph::Engine engine;
};

TEST_F(StackOfTasksTest, ControlEqualsTheReferenceSolverOnTheSameStack) {
  std::mt19937 generator(7);
  const int n = 20;
  auto& sot = make<StackOfTasks>("SOT", "sot");
  struct Level {
    graph::Matrix J;
    graph::Vector e;
    double gain;
  };
  const std::vector<Level> levels{{randomMatrix(6, n, generator), randomMatrix(6, 1, generator).col(0), 2.0},
                                  {randomMatrix(3, n, generator), randomMatrix(3, 1, generator).col(0), 0.5},
                                  {randomMatrix(8, n, generator), randomMatrix(8, 1, generator).col(0), 1.0}};
  for (std::size_t i = 0; i < levels.size(); ++i) {
    run(sot, "push", {makeTask("task" + std::to_string(i), levels[i].e, levels[i].J, levels[i].gain).name()});
  }
  std::vector<graph::Vector> rates;
  for (const Level& l : levels) rates.push_back(-l.gain * l.e);
  std::vector<solver::TaskLevel> reference;
  for (std::size_t i = 0; i < levels.size(); ++i) reference.push_back(solver::TaskLevel{levels[i].J, rates[i]});

  for (const double damping : {0.0, 0.1}) {
    sot.damping.set(damping);
    solver::ReferenceSolver straight;
    straight.reserve(n, 8, 3);
    const graph::Vector expected = straight.solve(reference, damping);
    const graph::Vector control = sot.control(engine.time());
    ASSERT_EQ(control.size(), n);
    EXPECT_LT((control - expected).norm(), 1e-8) << "damping " << damping;
    EXPECT_EQ(sot.failure(), "");
  }
  // Weighted (eq. 12).
  graph::Matrix A = randomMatrix(n, n, generator);
  const graph::Matrix W = A * A.transpose() + graph::Matrix::Identity(n, n);
  sot.damping.set(0.0);
  sot.weight.set(W);
  solver::ReferenceSolver straight;
  straight.reserve(n, 8, 3);
  const graph::Vector expected = straight.solve(reference, 0.0, &W);
  EXPECT_LT((sot.control(engine.time()) - expected).norm(), 1e-8);
  // The reference solver inside the entity gives the same.
  run(sot, "solver", {"reference"});
  EXPECT_LT((sot.control(engine.time()) - expected).norm(), 1e-10);
}

TEST_F(StackOfTasksTest, TaskStacksItsFeaturesAndAppliesTheGain) {
  auto& a = make<FeatureGeneric>("FeatureGeneric", "a");
  auto& b = make<FeatureGeneric>("FeatureGeneric", "b");
  a.errorIN.set((graph::Vector(2) << 1, 2).finished());
  a.jacobianIN.set(graph::Matrix::Constant(2, 4, 1.0));
  b.errorIN.set((graph::Vector(1) << 3).finished());
  b.jacobianIN.set(graph::Matrix::Constant(1, 4, 2.0));
  auto& task = make<Task>("Task", "task");
  run(task, "add", {"a"});
  run(task, "add", {"b"});
  EXPECT_THROW(run(task, "add", {"a"}), graph::GraphError);
  task.controlGain.set(3);
  const graph::Time t = engine.time();
  EXPECT_EQ(task.error(t), (graph::Vector(3) << 1, 2, 3).finished());
  EXPECT_EQ(task.task(t), (graph::Vector(3) << -3, -6, -9).finished());
  const graph::Matrix& J = task.jacobian(t);
  ASSERT_EQ(J.rows(), 3);
  EXPECT_EQ(J.row(2), graph::Matrix::Constant(1, 4, 2.0));

  // GainAdaptive in controlGain: λ(e) = (λ0 − λ∞)·exp(−slope·‖e‖) + λ∞.
  auto& gain = make<GainAdaptive>("GainAdaptive", "gain");
  run(gain, "set", {"4", "1", "2"});
  engine.pool().signal("gain.error").plug(task.error);
  task.controlGain.plug(gain.gain);
  const double expected = 3 * std::exp(-2 * std::sqrt(14.0)) + 1;
  EXPECT_NEAR(gain.gain(t), expected, 1e-15);
  EXPECT_LT((task.task(t) + expected * task.error(t)).norm(), 1e-14);

  run(task, "remove", {"a"});
  EXPECT_EQ(task.error(t).size(), 1);
  EXPECT_THROW(run(task, "remove", {"a"}), graph::GraphError);
  run(task, "clear");
  EXPECT_EQ(task.error(t).size(), 0);
}

TEST_F(StackOfTasksTest, DestroyingAFeatureDropsItFromItsTaskAndFromTheFeaturesAimingAtIt) {
  auto& com = make<FeatureGeneric>("FeatureGeneric", "featureCom");
  auto& comDes = make<FeatureGeneric>("FeatureGeneric", "featureComDes");
  auto& other = make<FeatureGeneric>("FeatureGeneric", "other");
  com.errorIN.set((graph::Vector(2) << 1, 2).finished());
  com.jacobianIN.set(graph::Matrix::Identity(2, 3));
  comDes.errorIN.set((graph::Vector(2) << 1, 1).finished());
  other.errorIN.set((graph::Vector(1) << 5).finished());
  other.jacobianIN.set(graph::Matrix::Ones(1, 3));
  com.sdes.set(graph::EntityRef{&comDes});
  auto& task = make<Task>("Task", "task");
  run(task, "add", {"featureCom"});
  run(task, "add", {"other"});
  EXPECT_EQ(task.error(1), (graph::Vector(3) << 0, 1, 5).finished());
  engine.pool().destroy("featureComDes");
  EXPECT_EQ(task.error(1), (graph::Vector(3) << 1, 2, 5).finished());  // s* = 0 now, seen at the same tick
  engine.pool().destroy("other");
  EXPECT_EQ(task.features().size(), 1u);
  EXPECT_EQ(task.error(1), (graph::Vector(2) << 1, 2).finished());
  EXPECT_EQ(task.jacobian(1).rows(), 2);
}

TEST_F(StackOfTasksTest, GainAdaptiveRefusesNegativeParameters) {
  auto& gain = make<GainAdaptive>("GainAdaptive", "gain");
  EXPECT_THROW(run(gain, "set", {"-1", "1", "1"}), graph::GraphError);
  EXPECT_EQ(run(gain, "params"), "1 1 0\n");
}

TEST_F(StackOfTasksTest, PushPopRmUpDownClearAndDisplay) {
  auto& sot = make<StackOfTasks>("SOT", "sot");
  const graph::Matrix J = graph::Matrix::Identity(2, 5);
  const graph::Vector e = graph::Vector::Ones(2);
  for (const char* name : {"t1", "t2", "t3"}) run(sot, "push", {makeTask(name, e, J, 1).name()});
  EXPECT_EQ(order(sot), (std::vector<std::string>{"t1", "t2", "t3"}));
  run(sot, "up", {"t3"});
  EXPECT_EQ(order(sot), (std::vector<std::string>{"t1", "t3", "t2"}));
  run(sot, "down", {"t1"});
  EXPECT_EQ(order(sot), (std::vector<std::string>{"t3", "t1", "t2"}));
  EXPECT_THROW(run(sot, "up", {"t3"}), graph::GraphError);
  EXPECT_THROW(run(sot, "down", {"t2"}), graph::GraphError);
  run(sot, "pop");
  EXPECT_EQ(order(sot), (std::vector<std::string>{"t3", "t1"}));
  run(sot, "rm", {"t3"});
  EXPECT_EQ(order(sot), (std::vector<std::string>{"t1"}));
  sot.control(engine.time());
  const std::string display = run(sot, "display");
  EXPECT_NE(display.find("1. t1: 2 rows, |e| = 1.41421"), std::string::npos) << display;
  EXPECT_EQ(sot.stackedTasks().size(), 1u);
  run(sot, "clear");
  EXPECT_TRUE(sot.tasks().empty());
  EXPECT_THROW(run(sot, "pop"), graph::GraphError);
  // An empty stack gives q̇ = 0 of the known size.
  EXPECT_EQ(sot.control(engine.time()), graph::Vector::Zero(5));

  // Destroying a task in the stack removes it.
  run(sot, "push", {"t2"});
  engine.pool().destroy("t2");
  EXPECT_TRUE(sot.tasks().empty());
}

TEST_F(StackOfTasksTest, BadCommandsFailAndLeaveTheStackUnchanged) {
  auto& sot = make<StackOfTasks>("SOT", "sot");
  run(sot, "push", {makeTask("t1", graph::Vector::Ones(2), graph::Matrix::Identity(2, 5), 1).name()});
  makeTask("wide", graph::Vector::Ones(2), graph::Matrix::Identity(2, 7), 1);
  auto expectFailure = [&](const std::string& command, std::vector<std::string> args, const std::string& words) {
    try {
      run(sot, command, args);
      ADD_FAILURE() << command << " should fail";
    } catch (const graph::GraphError& e) {
      for (std::size_t from = 0, to; from < words.size(); from = to + 1) {
        to = words.find('|', from);
        if (to == std::string::npos) to = words.size();
        const std::string word = words.substr(from, to - from);
        EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what() << " lacks " << word;
      }
    }
    EXPECT_EQ(order(sot), std::vector<std::string>{"t1"});
  };
  expectFailure("push", {"f_t1"}, "f_t1|not a task");
  expectFailure("push", {"t1"}, "t1|already");
  expectFailure("push", {"wide"}, "wide|7|5");
  expectFailure("rm", {"wide"}, "wide|not in the stack");
  expectFailure("up", {"wide"}, "wide");
  expectFailure("push", {"nobody"}, "nobody");
}

TEST_F(StackOfTasksTest, ResizeFixesTheJointCountAndNegativeDampingIsReported) {
  auto& sot = make<StackOfTasks>("SOT", "sot");
  run(sot, "resize", {"4"});
  makeTask("wide", graph::Vector::Ones(2), graph::Matrix::Identity(2, 7), 1);
  try {
    run(sot, "push", {"wide"});
    ADD_FAILURE() << "push should fail";
  } catch (const graph::GraphError& e) {
    EXPECT_NE(std::string(e.what()).find("7 columns"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("4 joints"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(sot.tasks().empty());
  EXPECT_EQ(sot.control(1), graph::Vector::Zero(4));
  EXPECT_NE(run(sot, "display").find("0 tasks"), std::string::npos);

  run(sot, "push", {makeTask("fits", graph::Vector::Ones(2), graph::Matrix::Identity(2, 4), 1).name()});
  EXPECT_NE(run(sot, "display").find("1. fits: not computed yet"), std::string::npos) << run(sot, "display");
  sot.damping.set(-1.0);
  EXPECT_EQ(sot.control(2), graph::Vector::Zero(4));
  EXPECT_NE(sot.failure().find("damping"), std::string::npos) << sot.failure();
  sot.damping.set(0.0);
  EXPECT_EQ(sot.control(3), (graph::Vector(4) << -1, -1, 0, 0).finished());
}

TEST_F(StackOfTasksTest, NaNOrAWrongSizeAtTickTimeGivesZeroControlAndNamesTheTask) {
  auto& sot = make<StackOfTasks>("SOT", "sot");
  const int n = 6;
  run(sot, "push", {makeTask("good", graph::Vector::Ones(2), graph::Matrix::Identity(2, n), 1).name()});
  run(sot, "push", {makeTask("bad", graph::Vector::Ones(3), graph::Matrix::Identity(3, n), 1).name()});
  auto& badFeature = dynamic_cast<FeatureGeneric&>(engine.pool().get("f_bad"));
  graph::Time t = 1;
  EXPECT_GT(sot.control(t).norm(), 0);
  EXPECT_EQ(sot.failure(), "");

  graph::Vector withNaN = graph::Vector::Ones(3);
  withNaN[1] = std::numeric_limits<double>::quiet_NaN();
  badFeature.errorIN.set(withNaN);
  EXPECT_EQ(sot.control(++t), graph::Vector::Zero(n));
  EXPECT_NE(sot.failure().find("'bad'"), std::string::npos) << sot.failure();
  EXPECT_NE(run(sot, "status").find("bad"), std::string::npos);

  badFeature.errorIN.set(graph::Vector::Ones(3));
  badFeature.jacobianIN.set(graph::Matrix::Identity(3, n + 2));
  EXPECT_EQ(sot.control(++t), graph::Vector::Zero(n));
  EXPECT_NE(sot.failure().find("'bad'"), std::string::npos) << sot.failure();
  EXPECT_NE(sot.failure().find(std::to_string(n + 2)), std::string::npos) << sot.failure();

  // A feature that cannot compute (unplugged input) is a failure of its task too.
  auto& lonely = make<FeatureGeneric>("FeatureGeneric", "lonely");
  auto& lonelyTask = make<Task>("Task", "lonelyTask");
  run(lonelyTask, "add", {"lonely"});
  run(sot, "rm", {"bad"});
  run(sot, "push", {"lonelyTask"});
  EXPECT_EQ(sot.control(++t), graph::Vector::Zero(n));
  EXPECT_NE(sot.failure().find("lonelyTask"), std::string::npos) << sot.failure();

  // Once the input is good again, so is the control.
  lonely.errorIN.set(graph::Vector::Ones(1));
  lonely.jacobianIN.set(graph::Matrix::Ones(1, n));
  EXPECT_GT(sot.control(++t).norm(), 0);
  EXPECT_EQ(sot.failure(), "");
  EXPECT_NE(run(sot, "status").find("ok"), std::string::npos);
}

}  // namespace
}  // namespace sot::core::test
