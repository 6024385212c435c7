// The small operators and the Tracer, created by name from the sot-core plugin.
#include <sot/core/tools/tracer.hh>
#include <sot/graph/engine.hh>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace sot::core::test {
namespace {

class OperatorsTest : public ::testing::Test {
 protected:
  void SetUp() override { engine.plugins().load("sot-core"); }
  graph::Entity& make(const std::string& className, const std::string& name) {
    return engine.pool().create(className, name);
  }
  void set(const std::string& signal, const graph::Value& value) { engine.pool().signal(signal).assign(value); }
  graph::Value get(const std::string& signal) { return engine.pool().signal(signal).read(engine.time()); }
  graph::Engine engine;
};

graph::Vector vec(std::initializer_list<double> values) {
  graph::Vector v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

TEST_F(OperatorsTest, AddSubstractStackAndSelect) {
  make("Add", "add");
  set("add.sin1", vec({1, 2, 3}));
  set("add.sin2", vec({10, 20, 30}));
  EXPECT_EQ(std::get<graph::Vector>(get("add.sout")), vec({11, 22, 33}));
  set("add.sin2", vec({1, 2}));
  EXPECT_THROW(get("add.sout"), graph::GraphError);

  make("Substract", "sub");
  set("sub.sin1", vec({1, 2, 3}));
  set("sub.sin2", vec({10, 20, 30}));
  EXPECT_EQ(std::get<graph::Vector>(get("sub.sout")), vec({-9, -18, -27}));

  make("Stack_of_vector", "stack");
  set("stack.sin1", vec({1, 2}));
  set("stack.sin2", vec({3}));
  EXPECT_EQ(std::get<graph::Vector>(get("stack.sout")), vec({1, 2, 3}));

  graph::Entity& selec = make("Selec_of_vector", "PGselec");
  engine.pool().signal("PGselec.sin").plug(engine.pool().signal("stack.sout"));
  selec.runCommand("selec", std::vector<std::string>{"1", "3"});
  EXPECT_EQ(std::get<graph::Vector>(get("PGselec.sout")), vec({2, 3}));
  selec.runCommand("selec", std::vector<std::string>{"1", "4"});
  EXPECT_THROW(get("PGselec.sout"), graph::GraphError);
  EXPECT_THROW(selec.runCommand("selec", std::vector<std::string>{"3", "1"}), graph::GraphError);

  graph::Entity& block = make("Selec_of_matrix", "block");
  graph::Matrix m(3, 4);
  m << 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12;
  set("block.sin", m);
  block.runCommand("selec", std::vector<std::string>{"1", "3", "2", "4"});
  graph::Matrix expected(2, 2);
  expected << 7, 8, 11, 12;
  EXPECT_EQ(std::get<graph::Matrix>(get("block.sout")), expected);
}

TEST_F(OperatorsTest, MultiplyInverseAndCompose) {
  make("Multiply_matrix_vector", "mv");
  graph::Matrix m(2, 3);
  m << 1, 2, 3, 4, 5, 6;
  set("mv.sin1", m);
  set("mv.sin2", vec({1, 0, -1}));
  EXPECT_EQ(std::get<graph::Vector>(get("mv.sout")), vec({-2, -2}));
  set("mv.sin2", vec({1, 0}));
  EXPECT_THROW(get("mv.sout"), graph::GraphError);

  // Compose [x y z roll pitch yaw] against Eigen's own rotations, in the free-flyer order.
  make("Compose", "compose");
  set("compose.sin", vec({0.1, -0.2, 0.3, 0.4, -0.5, 0.6}));
  const graph::Homogeneous pose = std::get<graph::Homogeneous>(get("compose.sout"));
  Eigen::Isometry3d expected = Eigen::Isometry3d::Identity();
  expected.translate(Eigen::Vector3d(0.1, -0.2, 0.3));
  expected.rotate(Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitZ()));
  expected.rotate(Eigen::AngleAxisd(-0.5, Eigen::Vector3d::UnitY()));
  expected.rotate(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()));
  EXPECT_LT((pose - expected.matrix()).norm(), 1e-15);

  // Inverse · original = identity, and the product of homogeneous matrices is their composition.
  make("Inverse", "inverse");
  engine.pool().signal("inverse.sin").plug(engine.pool().signal("compose.sout"));
  make("Multiply_of_homogeneous", "mh");
  engine.pool().signal("mh.sin1").plug(engine.pool().signal("inverse.sout"));
  engine.pool().signal("mh.sin2").plug(engine.pool().signal("compose.sout"));
  EXPECT_LT((std::get<graph::Homogeneous>(get("mh.sout")) - graph::Homogeneous::Identity()).norm(), 1e-15);
  EXPECT_LT((std::get<graph::Homogeneous>(get("inverse.sout")) - expected.inverse().matrix()).norm(), 1e-15);
}

TEST_F(OperatorsTest, Constants) {
  graph::Entity& v = make("VectorConstant", "v");
  v.runCommand("resize", std::vector<std::string>{"3"});
  EXPECT_EQ(std::get<graph::Vector>(get("v.sout")), graph::Vector::Zero(3));
  v.runCommand("fill", std::vector<std::string>{"2.5"});
  EXPECT_EQ(std::get<graph::Vector>(get("v.sout")), graph::Vector::Constant(3, 2.5));
  v.runCommand("set", std::vector<std::string>{"[2](1,-4)"});
  EXPECT_EQ(std::get<graph::Vector>(get("v.sout")), vec({1, -4}));
  EXPECT_THROW(v.runCommand("set", std::vector<std::string>{"[2](1)"}), graph::GraphError);

  graph::Entity& m = make("MatrixConstant", "m");
  m.runCommand("resize", std::vector<std::string>{"2", "3"});
  m.runCommand("eye", {});
  EXPECT_EQ(std::get<graph::Matrix>(get("m.sout")), graph::Matrix::Identity(2, 3));
  m.runCommand("set", std::vector<std::string>{"[1,2]((5,6))"});
  EXPECT_EQ(std::get<graph::Matrix>(get("m.sout")), (graph::Matrix(1, 2) << 5, 6).finished());
}

std::vector<std::vector<std::string>> readCsv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream cellsOf(line);
    for (std::string cell; std::getline(cellsOf, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

TEST_F(OperatorsTest, TracerRecordsEveryTickWhileStartedAndDumpsCsv) {
  // A vector the test changes before every tick, and a double computed from an input.
  graph::Entity& v = make("VectorConstant", "v");
  make("GainAdaptive", "gain");
  set("gain.error", vec({0}));
  auto& tracer = dynamic_cast<Tracer&>(make("Tracer", "tracer"));
  tracer.runCommand("add", std::vector<std::string>{"v.sout", "v"});
  tracer.runCommand("add", std::vector<std::string>{"gain.gain", "lambda"});
  EXPECT_THROW(tracer.runCommand("add", std::vector<std::string>{"gain.gain", "lambda"}), graph::GraphError);
  EXPECT_THROW(tracer.runCommand("add", std::vector<std::string>{"v.nothing", "x"}), graph::GraphError);
  v.runCommand("set", std::vector<std::string>{"[2](0,0)"});
  tracer.runCommand("start", {});
  for (int k = 1; k <= 5; ++k) {
    v.runCommand("set", std::vector<std::string>{"[2](" + std::to_string(k) + "," + std::to_string(-k) + ")"});
    engine.tick();
  }
  tracer.runCommand("stop", {});
  engine.tick();  // not recorded
  const std::string path =
      std::string(std::getenv("SOT_BINARY_DIR") ? std::getenv("SOT_BINARY_DIR") : ".") + "/tracer_test.csv";
  const std::string answer = tracer.runCommand("dump", std::vector<std::string>{path});
  EXPECT_NE(answer.find("writing 5 rows"), std::string::npos) << answer;
  const std::string written = tracer.runCommand("wait", {});
  EXPECT_EQ(written, "5 rows written to " + path + "\n");
  EXPECT_EQ(tracer.runCommand("wait", {}), "no dump under way\n");
  EXPECT_THROW(tracer.runCommand("dump", std::vector<std::string>{"/nonexistent-folder/t.csv"}), graph::GraphError);
  const auto rows = readCsv(path);
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"time", "v_0", "v_1", "lambda"}));
  for (int k = 1; k <= 5; ++k) {
    ASSERT_EQ(rows[k].size(), 4u);
    EXPECT_NEAR(std::stod(rows[k][0]), k * engine.dt(), 1e-12);
    EXPECT_EQ(std::stod(rows[k][1]), k);
    EXPECT_EQ(std::stod(rows[k][2]), -k);
    EXPECT_EQ(std::stod(rows[k][3]), 1);
  }

  // A ring buffer: with room for 3 rows, the last 3 ticks are kept, oldest first.
  tracer.runCommand("bufferSize", std::vector<std::string>{"3"});
  tracer.runCommand("start", {});
  for (int k = 1; k <= 5; ++k) {
    v.runCommand("set", std::vector<std::string>{"[2](" + std::to_string(10 * k) + ",0)"});
    engine.tick();
  }
  tracer.runCommand("dump", std::vector<std::string>{path});
  tracer.runCommand("wait", {});
  const auto ring = readCsv(path);
  ASSERT_EQ(ring.size(), 4u);
  EXPECT_EQ(std::stod(ring[1][1]), 30);
  EXPECT_EQ(std::stod(ring[3][1]), 50);

  // A recorded signal that disappears turns into NaN; recording goes on.
  engine.pool().destroy("gain");
  for (int k = 0; k < 2; ++k) engine.tick();
  tracer.runCommand("dump", std::vector<std::string>{path});
  tracer.runCommand("wait", {});
  const auto afterDestroy = readCsv(path);
  ASSERT_EQ(afterDestroy.size(), 4u);
  EXPECT_EQ(afterDestroy[3][3], "nan");
  EXPECT_EQ(std::stod(afterDestroy[3][1]), 50);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace sot::core::test
