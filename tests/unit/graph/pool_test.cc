#include <sot/graph/engine.hh>
#include <sot/graph/factory.hh>

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace sot {
namespace {

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const graph::GraphError& e) {
    return e.what();
  }
  return "(no error)";
}

class PoolTest : public ::testing::Test {
 protected:
  void SetUp() override { engine.plugins().load("sot-test-entities"); }
  graph::Engine engine;
  graph::Pool& pool = engine.pool();
};

TEST_F(PoolTest, CreatesEntitiesOfPluginClasses) {
  graph::Entity& e = pool.create("VectorSum", "sum");
  EXPECT_EQ(e.className(), "VectorSum");
  EXPECT_EQ(pool.find("sum"), &e);
  EXPECT_NE(e.findSignal("a"), nullptr);
}

TEST_F(PoolTest, UnknownClassSuggestsAndAddsNothing) {
  const auto before = pool.names();
  EXPECT_EQ(messageOf([&] { pool.create("VectorSun", "x"); }),
            "unknown entity class 'VectorSun' — did you mean 'VectorSum'? ('pool.listClasses' lists them)");
  EXPECT_EQ(pool.names(), before);
}

TEST_F(PoolTest, DuplicateAndInvalidNamesAreRefused) {
  pool.create("VectorSum", "s");
  EXPECT_EQ(messageOf([&] { pool.create("VectorSource", "s"); }), "an entity named 's' already exists (VectorSum)");
  EXPECT_EQ(pool.get("s").className(), "VectorSum");
  EXPECT_NE(messageOf([&] { pool.create("VectorSum", "9lives"); }).find("invalid entity name"), std::string::npos);
  EXPECT_EQ(pool.find("9lives"), nullptr);
}

TEST_F(PoolTest, UnknownEntityAndSignalSuggestNearestNames) {
  pool.create("VectorSum", "featureCom");
  EXPECT_EQ(messageOf([&] { pool.get("featureCo"); }), "unknown entity 'featureCo' — did you mean 'featureCom'?");
  EXPECT_EQ(messageOf([&] { pool.signal("featureCom.sun"); }),
            "unknown signal 'sun' of entity 'featureCom' (VectorSum) — did you mean 'sum'?");
  EXPECT_NE(messageOf([&] { pool.signal("featureCom"); }).find("expected ENTITY.SIGNAL"), std::string::npos);
}

TEST_F(PoolTest, BuiltInEntitiesCannotBeDestroyed) {
  EXPECT_THROW(pool.destroy("pool"), graph::GraphError);
  EXPECT_THROW(pool.destroy("engine"), graph::GraphError);
  EXPECT_THROW(pool.destroy("nobody"), graph::GraphError);
}

TEST_F(PoolTest, CommandsCheckArgumentCountAndKinds) {
  graph::Entity& e = pool.create("AllTypes", "all");
  const std::vector<std::string> none;
  const std::vector<std::string> notNumber{"abc"};
  const std::vector<std::string> tooMany{"1", "2", "3"};
  const std::vector<std::string> good{"2", "3"};
  EXPECT_EQ(messageOf([&] { e.runCommand("scale", none); }),
            "all.scale: expected from 1 to 2 arguments, got 0 (usage: scale FACTOR [TIMES])");
  EXPECT_EQ(messageOf([&] { e.runCommand("scale", notNumber); }),
            "all.scale: argument 1 (FACTOR): expected a number, got 'abc'");
  EXPECT_EQ(messageOf([&] { e.runCommand("scale", tooMany); }),
            "all.scale: expected from 1 to 2 arguments, got 3 (usage: scale FACTOR [TIMES])");
  auto& in = static_cast<graph::Input<double>&>(e.signal("doubleIn"));
  in.set(1.5);
  e.runCommand("scale", good);
  EXPECT_DOUBLE_EQ(in(0), 1.5 * 8);
  EXPECT_NE(messageOf([&] { e.runCommand("scal", none); }).find("did you mean 'scale'"), std::string::npos);
  const std::vector<std::string> ghost{"ghost"};
  EXPECT_NE(messageOf([&] { e.runCommand("point", ghost); }).find("unknown entity 'ghost'"), std::string::npos);
}

TEST_F(PoolTest, EveryEntityAnswersHelpSignalsAndPrint) {
  graph::Entity& e = pool.create("VectorSum", "s");
  const std::vector<std::string> none;
  const std::string help = e.runCommand("help", none);
  EXPECT_NE(help.find("- computations: number of computations of sum"), std::string::npos) << help;
  const std::string signals = e.runCommand("signals", none);
  EXPECT_NE(signals.find("in  a (vector): first term"), std::string::npos) << signals;
  EXPECT_NE(signals.find("out sum (vector): a + b"), std::string::npos) << signals;
  static_cast<graph::Input<graph::Vector>&>(e.signal("a")).set(graph::Vector::Ones(2));
  static_cast<graph::Input<graph::Vector>&>(e.signal("b")).set(graph::Vector::Ones(2));
  const std::string print = e.runCommand("print", none);
  EXPECT_NE(print.find("sum = [2](2,2)"), std::string::npos) << print;
  EXPECT_NE(pool.get("pool").runCommand("help", none).find("Pool:\n- list"), std::string::npos);
}

TEST_F(PoolTest, ListsEntitiesFeaturesAndTasks) {
  pool.create("VectorSum", "b");
  pool.create("VectorSource", "a");
  const std::vector<std::string> none;
  EXPECT_EQ(pool.get("pool").runCommand("list", none),
            "a (VectorSource)\nb (VectorSum)\nengine (Engine)\npool (Pool)\n");
  EXPECT_EQ(pool.get("pool").runCommand("listFeature", none), "");
}

TEST_F(PoolTest, DestroyClearsEntityReferences) {
  graph::Entity& holder = pool.create("AllTypes", "holder");
  pool.create("VectorSum", "target");
  const std::vector<std::string> target{"target"};
  holder.runCommand("point", target);
  auto& ref = static_cast<graph::Input<graph::EntityRef>&>(holder.signal("ref"));
  EXPECT_EQ(ref(0).entity, pool.find("target"));
  pool.destroy("target");
  EXPECT_EQ(ref(0).entity, nullptr);
}

TEST_F(PoolTest, WritegraphIsAcceptedByDot) {
  graph::Entity& a = pool.create("VectorSource", "src");
  graph::Entity& b = pool.create("VectorSum", "sum");
  b.signal("a").plug(a.signal("out"));
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("sot-graph-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::vector<std::string> file{(dir / "g.dot").string()};
  pool.get("pool").runCommand("writegraph", file);
  std::ifstream in(file[0]);
  const std::string dot((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(dot.find("\"src\" -> \"sum\" [label=\"out -> a\"]"), std::string::npos) << dot;
  // Name and class on two lines: dot's own line break, not an escaped backslash.
  // Each node in the colour its plugin's category declares, black without one.
  EXPECT_NE(dot.find("\"src\" [label=\"src\\nVectorSource\", color=\"orange\"]"), std::string::npos) << dot;
  EXPECT_NE(dot.find("\"sum\" [label=\"sum\\nVectorSum\", color=black]"), std::string::npos) << dot;
  EXPECT_EQ(pool.get("pool").runCommand("graph", std::vector<std::string>{}), dot);
  const std::string png = (dir / "g.png").string();
  ASSERT_EQ(std::system(("dot -Tpng -o " + png + " " + file[0]).c_str()), 0);
  EXPECT_GT(std::filesystem::file_size(png), 100u);
  std::filesystem::remove_all(dir);
}

// It runs between two ticks: a FIFO would make it wait for a reader, or for the reader to read.
TEST_F(PoolTest, WritegraphRefusesWhatIsNotARegularFileAtOnce) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("sot-graph-fifo-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string fifo = (dir / "graph.fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto started = std::chrono::steady_clock::now();
  // No reader: opening fails at once instead of waiting for one.
  EXPECT_NE(messageOf([&] {
              pool.get("pool").runCommand("writegraph", std::vector<std::string>{fifo});
            }).find("pool.writegraph: cannot write '" + fifo + "'"),
            std::string::npos);
  // A reader that never reads: refused as a FIFO, nothing written.
  const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0);
  EXPECT_EQ(messageOf([&] { pool.get("pool").runCommand("writegraph", std::vector<std::string>{fifo}); }),
            "pool.writegraph: '" + fifo + "' is not a regular file");
  char byte = 0;
  EXPECT_LE(::read(reader, &byte, 1), 0);  // nothing was written (EOF, or EAGAIN)
  ::close(reader);
  EXPECT_EQ(messageOf([&] { pool.get("pool").runCommand("writegraph", std::vector<std::string>{"/dev/zero"}); }),
            "pool.writegraph: '/dev/zero' is not a regular file");
  EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(1));
  std::filesystem::remove_all(dir);
}

TEST_F(PoolTest, UnloadIsRefusedWhileInstancesLiveAndListsThem) {
  pool.create("VectorSum", "s1");
  pool.create("AllTypes", "t1");
  const std::string message = messageOf([&] { engine.plugins().unload("sot-test-entities", pool); });
  EXPECT_NE(message.find("s1 (VectorSum)"), std::string::npos) << message;
  EXPECT_NE(message.find("t1 (AllTypes)"), std::string::npos) << message;
  EXPECT_TRUE(engine.plugins().isLoaded("sot-test-entities"));
  pool.destroy("s1");
  pool.destroy("t1");
  engine.plugins().unload("sot-test-entities", pool);
  EXPECT_FALSE(engine.plugins().isLoaded("sot-test-entities"));
  EXPECT_THROW(pool.create("VectorSum", "s2"), graph::GraphError);
  // And back again.
  const auto classes = engine.plugins().load("sot-test-entities");
  EXPECT_EQ(classes, (std::vector<std::string>{"AllTypes", "VectorSource", "VectorSum"}));
  pool.create("VectorSum", "s2");
}

TEST_F(PoolTest, MissingPluginNamesTheSearchPath) {
  const std::string message = messageOf([&] { engine.plugins().load("no-such-plugin"); });
  EXPECT_NE(message.find("no plugin 'no-such-plugin'"), std::string::npos) << message;
  EXPECT_NE(message.find("SOT_PLUGIN_PATH"), std::string::npos) << message;
}

}  // namespace
}  // namespace sot
