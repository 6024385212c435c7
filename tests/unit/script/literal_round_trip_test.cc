// What `get` prints reads back through `set` to the same value, for every signal type; the
// values are made here, independently of the printer.
#include "script_fixture.hh"

#include <sot/graph/value_text.hh>

#include <Eigen/Geometry>

#include <bit>
#include <random>

namespace sot::script::test {
namespace {

class LiteralRoundTripTest : public ScriptTest {
 protected:
  void SetUp() override { run("loadPlugin sot-test-entities\nnew AllTypes all\nnew VectorSum other"); }

  // set LITERAL, get, set what get printed, get again: both reads must give `expected`.
  template <class T> void expectRoundTrip(const std::string& signal, const std::string& literal, const T& expected) {
    SCOPED_TRACE(signal + " " + literal);
    run("set all." + signal + " " + literal);
    EXPECT_TRUE(valueOf<T>("all." + signal) == expected);
    const std::string printed = run("get all." + signal);
    ASSERT_FALSE(printed.empty());
    ASSERT_EQ(printed.back(), '\n');
    run("set all." + signal + " " + printed.substr(0, printed.size() - 1));
    EXPECT_TRUE(valueOf<T>("all." + signal) == expected);
    EXPECT_EQ(run("get all." + signal), printed);
  }
};

bool sameBits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

TEST_F(LiteralRoundTripTest, Doubles) {
  expectRoundTrip("doubleIn", "1.5", 1.5);
  expectRoundTrip("doubleIn", "-2e-3", -0.002);
  expectRoundTrip("doubleIn", "+7", 7.0);
  expectRoundTrip("doubleIn", "1e300", 1e300);
  run("set all.doubleIn -0");
  EXPECT_TRUE(sameBits(valueOf<double>("all.doubleIn"), -0.0));
  run("set all.doubleIn " + run("get all.doubleIn"));
  EXPECT_TRUE(sameBits(valueOf<double>("all.doubleIn"), -0.0));
}

TEST_F(LiteralRoundTripTest, RandomDoublesComeBackBitForBit) {
  std::mt19937_64 random(7);
  for (int i = 0; i < 2000; ++i) {
    double x = std::bit_cast<double>(random());
    if (!std::isfinite(x)) continue;
    input<double>("all.doubleIn").set(x);
    const std::string printed = run("get all.doubleIn");
    input<double>("all.doubleIn").set(0.0);
    run("set all.doubleIn " + printed);
    ASSERT_TRUE(sameBits(valueOf<double>("all.doubleIn"), x)) << printed;
  }
}

TEST_F(LiteralRoundTripTest, IntsAndBools) {
  expectRoundTrip("intIn", "-42", -42);
  expectRoundTrip("intIn", "2147483647", 2147483647);
  expectRoundTrip("boolIn", "true", true);
  expectRoundTrip("boolIn", "0", false);
  expectRoundTrip("boolIn", "1", true);
}

TEST_F(LiteralRoundTripTest, Vectors) {
  expectRoundTrip("vectorIn", "[3](0,-0,0.64)", graph::Vector((graph::Vector(3) << 0, -0.0, 0.64).finished()));
  expectRoundTrip("vectorIn", "[0]()", graph::Vector(0));
  expectRoundTrip("vectorIn", "[ 2 ] ( 1e-310 , -3.25 )",
                  graph::Vector((graph::Vector(2) << 1e-310, -3.25).finished()));
  graph::Vector big = graph::Vector::LinSpaced(36, -1.0, 1.0) / 3.0;
  input<graph::Vector>("all.vectorIn").set(big);
  const std::string printed = run("get all.vectorIn");
  input<graph::Vector>("all.vectorIn").set(graph::Vector(0));
  run("set all.vectorIn " + printed);
  EXPECT_EQ(valueOf<graph::Vector>("all.vectorIn"), big);
}

TEST_F(LiteralRoundTripTest, Matrices) {
  expectRoundTrip("matrixIn", "[2,3]((1,2,3),(4,5,6))",
                  graph::Matrix((graph::Matrix(2, 3) << 1, 2, 3, 4, 5, 6).finished()));
  expectRoundTrip("matrixIn", "[1,1]( ( -0.5 ) )", graph::Matrix((graph::Matrix(1, 1) << -0.5).finished()));
  expectRoundTrip("matrixIn", "[0,4]()", graph::Matrix(0, 4));
  expectRoundTrip("matrixIn", "[2,0]((),())", graph::Matrix(2, 0));
  std::mt19937 random(3);
  std::uniform_real_distribution<double> uniform(-10, 10);
  graph::Matrix m(6, 36);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = uniform(random);
  input<graph::Matrix>("all.matrixIn").set(m);
  const std::string printed = run("get all.matrixIn");
  input<graph::Matrix>("all.matrixIn").set(graph::Matrix(0, 0));
  run("set all.matrixIn " + printed);
  EXPECT_EQ(valueOf<graph::Matrix>("all.matrixIn"), m);
}

TEST_F(LiteralRoundTripTest, HomogeneousMatrices) {
  graph::Homogeneous h = graph::Homogeneous::Identity();
  h.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  h.topRightCorner<3, 1>() = Eigen::Vector3d(0.1, -0.2, 0.6487);
  input<graph::Homogeneous>("all.homogeneousIn").set(h);
  const std::string printed = run("get all.homogeneousIn");
  EXPECT_EQ(printed.substr(0, 7), "[4,4]((");
  expectRoundTrip("homogeneousIn", printed.substr(0, printed.size() - 1), h);
  expectRoundTrip(
      "homogeneousIn", "[4,4]((1,0,0,1),(0,1,0,2),(0,0,1,3),(0,0,0,1))",
      graph::Homogeneous((graph::Homogeneous() << 1, 0, 0, 1, 0, 1, 0, 2, 0, 0, 1, 3, 0, 0, 0, 1).finished()));
}

TEST_F(LiteralRoundTripTest, Flags) {
  expectRoundTrip("flagsIn", "111000", graph::Flags::fromBits("111000"));
  expectRoundTrip("flagsIn", "*", graph::Flags::all());
  expectRoundTrip("flagsIn", "0001", graph::Flags::fromBits("0001"));
  run("set all.flagsIn 101");
  const graph::Flags f = valueOf<graph::Flags>("all.flagsIn");
  EXPECT_TRUE(f[0]);
  EXPECT_FALSE(f[1]);
  EXPECT_TRUE(f[2]);
  EXPECT_FALSE(f[3]);  // bits past the written ones are 0
}

TEST_F(LiteralRoundTripTest, Strings) {
  expectRoundTrip("stringIn", "plain", std::string("plain"));
  expectRoundTrip("stringIn", "\"two words # not a comment\"", std::string("two words # not a comment"));
  expectRoundTrip("stringIn", "\"\"", std::string());
  expectRoundTrip("stringIn", "\"  padded \"", std::string("  padded "));
  expectRoundTrip("stringIn", "\"say \\\"hi\\\"\\n\\\\\"", std::string("say \"hi\"\n\\"));
  expectRoundTrip("stringIn", "a\"b\"c", std::string("a\"b\"c"));
}

TEST_F(LiteralRoundTripTest, EntityReferences) {
  expectRoundTrip("ref", "other", graph::EntityRef{engine.pool().find("other")});
  expectRoundTrip("ref", "none", graph::EntityRef{});
}

}  // namespace
}  // namespace sot::script::test
