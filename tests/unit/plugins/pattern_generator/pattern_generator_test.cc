#include "hrp2_fixture.hh"

#include <sot/graph/engine.hh>
#include <sot/graph/signal.hh>
#include <sot/model/center_of_mass.hh>
#include <sot/model/forward_kinematics.hh>

#include <gtest/gtest.h>

#include <sstream>

namespace sot::pattern_generator {
namespace {

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

class PatternGeneratorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    engine.plugins().load("sot-pattern-generator");
    pg = &engine.pool().create("PatternGenerator", "pg");
    static_cast<graph::Input<graph::Vector>&>(pg->signal("position")).set(test::halfSitting());
  }
  std::string run(const std::string& command, const std::string& line) {
    const std::vector<std::string> args = words(line);
    return pg->runCommand(command, args);
  }
  std::string error(const std::string& command, const std::string& line) {
    try {
      run(command, line);
    } catch (const graph::GraphError& e) {
      return e.what();
    }
    return "(no error)";
  }
  template <class T> const T& read(const char* signal) {
    return static_cast<graph::Output<T>&>(pg->signal(signal))(engine.time());
  }
  double inprocess() { return read<graph::Vector>("inprocess")[0]; }

  graph::Engine engine;
  graph::Entity* pg = nullptr;
  model::Model model = model::loadUrdf(test::hrp2Urdf());
  model::Data data{model};
};

TEST_F(PatternGeneratorTest, BadParsecmdLinesAreErrorsNamingTheFault) {
  EXPECT_EQ(error("parsecmd", ":stepsq 0 -0.095 0"),
            "pg.parsecmd: unknown command ':stepsq' — did you mean ':stepseq'? (commands: :samplingperiod "
            ":previewcontroltime :comheight :singlesupporttime :doublesupporttime :stepheight :zmpcorrection "
            ":stepseq :stop :velocity)");
  EXPECT_EQ(error("parsecmd", "singlesupporttime 0.7").rfind("pg.parsecmd: unknown command 'singlesupporttime'", 0),
            0u);
  EXPECT_EQ(error("parsecmd", ":singlesupporttime abc"),
            "pg.parsecmd :singlesupporttime: expected a number, got 'abc'");
  EXPECT_EQ(error("parsecmd", ":singlesupporttime -1"),
            "pg.parsecmd :singlesupporttime: expected more than 0 and at most 10 s, got '-1'");
  EXPECT_EQ(error("parsecmd", ":singlesupporttime"), "pg.parsecmd :singlesupporttime: expected 1 argument, got 0");
  EXPECT_EQ(error("parsecmd", ":comheight 0.8 0.9"), "pg.parsecmd :comheight: expected 1 argument, got 2");
  EXPECT_EQ(error("parsecmd", ":zmpcorrection 1.5"), "pg.parsecmd :zmpcorrection: expected a whole number, got '1.5'");
  EXPECT_EQ(error("parsecmd", ":zmpcorrection 7"),
            "pg.parsecmd :zmpcorrection: expected 0 (off) to 4 correction passes, got '7'");
  EXPECT_EQ(error("parsecmd", ":stepseq 0 -0.095"),
            "pg.parsecmd :stepseq: expected triples DX DY DTHETA (the support foot first), got 2 numbers");
  EXPECT_EQ(error("parsecmd", ":stepseq 0 -0.095 0 0.2 x 0"),
            "pg.parsecmd :stepseq (step 2): expected a number, got 'x'");
  EXPECT_EQ(error("parsecmd", ":stop now"), "pg.parsecmd :stop: takes no argument, got 1");
  EXPECT_EQ(error("parsecmd", "").rfind("pg.parsecmd: expected a command", 0), 0u);
  EXPECT_EQ(error("addStep", "0.2 0.19"), "pg.addStep: expected 3 arguments, got 2 (usage: addStep DX DY DTHETA)");
  EXPECT_EQ(inprocess(), 0.0);
}

TEST_F(PatternGeneratorTest, InfeasibleStepsAreRefusedWithTheReason) {
  EXPECT_EQ(error("parsecmd", ":stepseq 0 -0.095 0 0.2 0.19 0 0.45 -0.19 0"),
            "pg: walk refused: step 3 refused: stride of 0.45 m (at most 0.3 m)");
  EXPECT_EQ(error("parsecmd", ":stepseq 0 -0.095 0 0.0 0.19 45"),
            "pg: walk refused: step 2 refused: turn of 45° (at most 30° a step)");
  EXPECT_NE(error("parsecmd", ":stepseq 0 -0.095 0 0.1 -0.1 0").find("the feet would cross"), std::string::npos);
  engine.tick();
  EXPECT_EQ(inprocess(), 0.0);
}

TEST_F(PatternGeneratorTest, StandingOutputsHoldTheRobotWhereItIs) {
  engine.tick();
  const Eigen::VectorXd q = test::halfSitting();
  EXPECT_EQ(read<graph::Vector>("jointref"), q);
  model::forwardKinematics(model, data, q);
  EXPECT_LT((read<graph::Vector>("comref") - model::centerOfMass(model, data)).norm(), 1e-12);
  EXPECT_TRUE(
      read<graph::Homogeneous>("leftfootref").isApprox(data.framePlacements[model.frameIndex("LLEG_LINK5")].matrix()));
  EXPECT_EQ(read<int>("contactphase"), 0);
}

TEST_F(PatternGeneratorTest, WalksFromStepseqUntilInprocessFalls) {
  run("parsecmd", ":singlesupporttime 0.7");
  run("parsecmd", ":doublesupporttime 0.1");
  run("parsecmd", ":stepseq 0 -0.095 0 0.2 0.19 0 0.2 -0.19 0");
  EXPECT_EQ(inprocess(), 1.0);  // from the command on
  EXPECT_EQ(error("parsecmd", ":stepseq 0 -0.095 0 0.2 0.19 0"),
            "pg.parsecmd :stepseq: already walking; use 'pg.addStep' or ':stop'");
  EXPECT_EQ(error("parsecmd", ":stepheight 0.04"),
            "pg.parsecmd :stepheight: cannot change while walking (it applies to walks planned after)");
  const int rightAnkle = model.frameIndex("RLEG_LINK5"), leftAnkle = model.frameIndex("LLEG_LINK5");
  int ticks = 0, singleSupportTicks = 0;
  double worst = 0;
  while (ticks < 5000) {
    engine.tick();
    ++ticks;
    if (inprocess() == 0.0) break;
    const graph::Vector& q = read<graph::Vector>("jointref");
    ASSERT_EQ(q.size(), 36);
    model::forwardKinematics(model, data, q);
    worst = std::max(worst, (model::centerOfMass(model, data) - read<graph::Vector>("comref")).norm());
    worst = std::max(worst, (data.framePlacements[rightAnkle].translation() -
                             read<graph::Homogeneous>("rightfootref").topRightCorner<3, 1>())
                                .norm());
    worst = std::max(worst, (data.framePlacements[leftAnkle].translation() -
                             read<graph::Homogeneous>("leftfootref").topRightCorner<3, 1>())
                                .norm());
    EXPECT_EQ(read<graph::Vector>("waistposition"), q.head<3>());
    EXPECT_EQ(read<graph::Vector>("waistattitude"), q.segment<3>(3));
    if (read<int>("contactphase") != 0) ++singleSupportTicks;
  }
  EXPECT_LT(worst, 1e-6);
  // 1 s hold, 1 s to the first foot, 3 steps of 0.8 s (the closing one included), 2.5 s hold.
  EXPECT_EQ(ticks, 200 + 200 + 3 * 160 - 20 + 500 + 1);
  EXPECT_EQ(singleSupportTicks, 3 * 140);
  // After the walk: the last sample is held; the feet side by side 0.4 m ahead.
  EXPECT_NEAR(read<graph::Homogeneous>("rightfootref")(0, 3), 0.00949046 + 0.4, 1e-6);
  EXPECT_NEAR(read<graph::Homogeneous>("leftfootref")(0, 3), 0.00949046 + 0.4, 1e-6);
  EXPECT_NEAR(read<graph::Vector>("comref")[0], 0.00949046 + 0.4, 2e-3);
  const graph::Vector& zmp = read<graph::Vector>("zmpplan");
  EXPECT_NEAR(zmp[0], 0.00949046 + 0.4, 2e-3);
  EXPECT_EQ(error("parsecmd", ":stepheight 0.04"), "(no error)");  // not walking any more
}

// The plan a viewer draws: the footprints still to be landed, each x y θ side, fewer after each
// landing, where the feet then stand.
TEST_F(PatternGeneratorTest, FootprintsAreThoseNotYetLanded) {
  EXPECT_EQ(read<graph::Vector>("footprints").size(), 0);
  run("parsecmd", ":stepseq 0 -0.095 0 0.2 0.19 0 0.2 -0.19 0");
  engine.tick();
  const graph::Vector plan = read<graph::Vector>("footprints");
  // Left at 0.2, right at 0.4, then the closing step brings the left beside it.
  ASSERT_EQ(plan.size(), 12);
  const double x0 = 0.00949046;
  EXPECT_NEAR(plan[0], x0 + 0.2, 1e-6);
  EXPECT_NEAR(plan[1], 0.095, 0.01);
  EXPECT_EQ(plan[3], 1.0);
  EXPECT_NEAR(plan[4], x0 + 0.4, 1e-6);
  EXPECT_NEAR(plan[5], -0.095, 0.01);
  EXPECT_EQ(plan[7], 0.0);
  EXPECT_NEAR(plan[8], x0 + 0.4, 1e-6);
  EXPECT_EQ(plan[11], 1.0);
  for (int k : {2, 6, 10}) EXPECT_EQ(plan[k], 0.0);
  std::vector<Eigen::Index> sizes{plan.size()};
  while (inprocess() == 1.0) {
    engine.tick();
    const Eigen::Index size = read<graph::Vector>("footprints").size();
    if (size != sizes.back()) sizes.push_back(size);
  }
  EXPECT_EQ(sizes, (std::vector<Eigen::Index>{12, 8, 4, 0}));
  EXPECT_NEAR(read<graph::Homogeneous>("rightfootref")(0, 3), plan[4], 1e-6);
  EXPECT_NEAR(read<graph::Homogeneous>("leftfootref")(0, 3), plan[8], 1e-6);
}

TEST_F(PatternGeneratorTest, AddStepStartsAWalkWhenStandingAndExtendsOneUnderWay) {
  run("addStep", "0.2 0.19 0");
  EXPECT_EQ(inprocess(), 1.0);
  for (int i = 0; i < 450; ++i) engine.tick();
  run("addStep", "0.2 -0.19 0");
  while (inprocess() == 1.0) engine.tick();
  EXPECT_NEAR(read<graph::Homogeneous>("rightfootref")(0, 3), 0.00949046 + 0.4, 1e-6);
  EXPECT_NEAR(read<graph::Homogeneous>("leftfootref")(0, 3), 0.00949046 + 0.4, 1e-6);
}

TEST_F(PatternGeneratorTest, StopFinishesAtTheNextDoubleSupport) {
  run("parsecmd", ":stepseq 0 -0.095 0 0.2 0.19 0 0.2 -0.19 0 0.2 0.19 0 0.2 -0.19 0");
  for (int i = 0; i < 450; ++i) engine.tick();  // the first step is under way
  EXPECT_EQ(read<int>("contactphase"), 2);
  run("parsecmd", ":stop");
  int ticks = 0;
  while (inprocess() == 1.0) {
    engine.tick();
    ++ticks;
  }
  EXPECT_LT(ticks, 400 + 500 + 10);  // the rest of the step, then the 2.5 s hold
  EXPECT_NEAR(read<graph::Homogeneous>("leftfootref")(0, 3), 0.00949046 + 0.2, 1e-6);
  EXPECT_NEAR(read<graph::Homogeneous>("rightfootref")(0, 3), 0.00949046, 1e-6);
}

TEST_F(PatternGeneratorTest, ReferencesAreInterpolatedWhenTheEngineTicksFaster) {
  engine.setDt(0.001);
  run("parsecmd", ":stepseq 0 -0.095 0 0.2 0.19 0");
  for (int i = 0; i < 1501; ++i) engine.tick();
  const graph::Vector a = read<graph::Vector>("comref");
  engine.tick();
  const graph::Vector b = read<graph::Vector>("comref");
  engine.tick();
  const graph::Vector c = read<graph::Vector>("comref");
  EXPECT_GT((b - a).norm(), 0);
  EXPECT_LT((c - 2 * b + a).norm(), 1e-6);  // straight between two 5 ms samples
}

}  // namespace
}  // namespace sot::pattern_generator
