// Every builtin of docs/script-language.md and entity commands, checked against the graph itself.
#include "script_fixture.hh"

#include <sot/graph/factory.hh>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace sot::script::test {
namespace {

class BuiltinsTest : public ScriptTest {
 protected:
  void SetUp() override { run("loadPlugin sot-test-entities"); }
};

TEST_F(BuiltinsTest, LoadPluginRegistersItsClasses) {
  EXPECT_TRUE(engine.plugins().isLoaded("sot-test-entities"));
  graph::ClassInfo info;
  EXPECT_TRUE(graph::ClassRegistry::instance().find("VectorSum", info));
  run("loadPlugin sot-test-entities");  // loading again is harmless
  EXPECT_EQ(engine.plugins().loaded().size(), 1u);
}

TEST(BuiltinsByPathTest, LoadPluginTakesALongPathToASharedLibrary) {
  const char* pluginPath = std::getenv("SOT_PLUGIN_PATH");
  ASSERT_NE(pluginPath, nullptr) << "run through ctest";
  TemporaryFolder folder;
  const std::filesystem::path deep = folder.path() / std::string(150, 'd');
  std::filesystem::create_directories(deep);
  std::filesystem::create_symlink(std::filesystem::path(pluginPath) / "sot-test-entities.so", deep / "tests.so");
  graph::Engine engine;
  Interpreter interpreter(engine);
  interpreter.runText("loadPlugin " + (deep / "tests.so").string() + "\nnew VectorSum s");
  EXPECT_EQ(engine.pool().get("s").className(), "VectorSum");
}

TEST_F(BuiltinsTest, UnloadPluginRefusesWhileEntitiesLiveThenUnloads) {
  run("new VectorSum s");
  const std::string error = failure("unloadPlugin sot-test-entities");
  EXPECT_NE(error.find("s (VectorSum)"), std::string::npos) << error;
  EXPECT_TRUE(engine.plugins().isLoaded("sot-test-entities"));
  run("destroy s\nunloadPlugin sot-test-entities");
  EXPECT_FALSE(engine.plugins().isLoaded("sot-test-entities"));
  graph::ClassInfo info;
  EXPECT_FALSE(graph::ClassRegistry::instance().find("VectorSum", info));
}

TEST_F(BuiltinsTest, NewAndDestroy) {
  run("new VectorSum s\nnew VectorSource src");
  ASSERT_NE(engine.pool().find("s"), nullptr);
  EXPECT_EQ(engine.pool().get("s").className(), "VectorSum");
  EXPECT_EQ(engine.pool().get("src").className(), "VectorSource");
  run("destroy s");
  EXPECT_EQ(engine.pool().find("s"), nullptr);
  EXPECT_NE(engine.pool().find("src"), nullptr);
}

TEST_F(BuiltinsTest, PlugSetGetAndUnplug) {
  run("new VectorSource src\nnew VectorSum s\n"
      "set src.value [3](1,2,3)\nplug src.out s.a\nset s.b [3](10, 20, 30)");
  EXPECT_EQ(engine.pool().signal("s.a").source(), &engine.pool().signal("src.out"));
  const graph::Vector expected = (graph::Vector(3) << 11, 22, 33).finished();
  EXPECT_EQ(valueOf<graph::Vector>("s.sum"), expected);
  EXPECT_EQ(run("get s.sum"), "[3](11,22,33)\n");
  run("set src.value [3](0.5,0,0)");
  EXPECT_EQ(valueOf<graph::Vector>("s.sum"), (graph::Vector(3) << 10.5, 20, 30).finished());
  run("unplug s.a");
  EXPECT_EQ(engine.pool().signal("s.a").source(), nullptr);
}

TEST_F(BuiltinsTest, SetUnplugsAPluggedInput) {
  run("new VectorSource src\nnew VectorSum s\nset src.value [1](1)\nplug src.out s.a\nset s.a [1](7)");
  EXPECT_EQ(engine.pool().signal("s.a").source(), nullptr);
  EXPECT_EQ(valueOf<graph::Vector>("s.a"), (graph::Vector(1) << 7).finished());
}

TEST_F(BuiltinsTest, ComputeEvaluatesAtTheGivenTick) {
  run("new VectorSource src\nset src.value [1](4)");
  auto& out = static_cast<graph::Output<graph::Vector>&>(engine.pool().signal("src.out"));
  run("compute src.out 42");
  EXPECT_EQ(out.lastComputed(), 42);
  EXPECT_EQ(out.cached(), (graph::Vector(1) << 4).finished());
  run("compute src.out");  // now: the engine's time, 0 here
  EXPECT_EQ(out.lastComputed(), engine.time());
  EXPECT_EQ(run("src.computations"), "2\n");
}

TEST_F(BuiltinsTest, GetReadsAtTheEngineTime) {
  run("new VectorSource src\nset src.value [1](1)\nengine.tick 5\nget src.out");
  EXPECT_EQ(engine.time(), 5);
  EXPECT_EQ(static_cast<graph::Output<graph::Vector>&>(engine.pool().signal("src.out")).lastComputed(), 5);
}

TEST_F(BuiltinsTest, RunResolvesRelativeToTheIncludingScript) {
  TemporaryFolder folder;
  folder.write("sub/make.sot", "new VectorSource made\nrun deeper/set.sot\n");
  folder.write("sub/deeper/set.sot", "set made.value [2](1,-1)\nget made.out\n");
  const std::string main = folder.write("main.sot", "loadPlugin sot-test-entities\nrun sub/make.sot\n");
  EXPECT_EQ(interpreter.runFile(main), "[2](1,-1)\n");
  EXPECT_NE(engine.pool().find("made"), nullptr);
}

TEST_F(BuiltinsTest, RunFromTextResolvesAgainstTheWorkingFolder) {
  TemporaryFolder folder;
  folder.write("here.sot", "new VectorSum fromHere\n");
  const std::filesystem::path previous = std::filesystem::current_path();
  std::filesystem::current_path(folder.path());
  run("run here.sot");
  std::filesystem::current_path(previous);
  EXPECT_NE(engine.pool().find("fromHere"), nullptr);
}

TEST_F(BuiltinsTest, HelpListsEveryBuiltinAndExplainsOne) {
  const std::string all = run("help");
  for (const std::string& builtin : Interpreter::builtins()) {
    EXPECT_NE(all.find("- " + builtin), std::string::npos) << builtin;
  }
  EXPECT_EQ(Interpreter::builtins().size(), 11u);
  EXPECT_EQ(run("help plug").substr(0, 22), "usage: plug A.out B.in");
  run("new AllTypes all");
  EXPECT_EQ(run("help all.scale").substr(0, 32), "usage: all.scale FACTOR [TIMES]\n");
  EXPECT_EQ(run("help all"), engine.pool().get("all").helpText());
  EXPECT_NE(run("help all.vectorIn").find("input signal all.vectorIn (vector)"), std::string::npos);
}

TEST_F(BuiltinsTest, EntityCommandsGetTheirArguments) {
  run("new AllTypes all");
  EXPECT_EQ(run("all.echo a b   c"), "a b c\n");
  EXPECT_EQ(run("all.echo \"two words\" x"), "two words x\n");
  run("set all.doubleIn 1.5\nall.scale 2 3");
  EXPECT_DOUBLE_EQ(valueOf<double>("all.doubleIn"), 12.0);
  run("new VectorSum target\nall.point target");
  EXPECT_EQ(valueOf<graph::EntityRef>("all.ref").entity, engine.pool().find("target"));
}

TEST_F(BuiltinsTest, PoolAndEngineCommands) {
  run("new VectorSum s\nnew AllTypes all");
  EXPECT_EQ(run("pool.list"), "all (AllTypes)\nengine (Engine)\npool (Pool)\ns (VectorSum)\n");
  EXPECT_EQ(run("pool.listFeature"), "");
  EXPECT_EQ(run("pool.listTask"), "");
  EXPECT_EQ(run("pool.help").substr(0, 6), "Pool:\n");
  run("engine.tick 7");
  EXPECT_EQ(engine.time(), 7);
  EXPECT_EQ(run("engine.time"), "7\n");
  TemporaryFolder folder;
  const std::string dot = (folder.path() / "graph.dot").string();
  run("plug all.vectorOut s.a\npool.writegraph " + dot);
  std::ifstream in(dot);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), engine.pool().graphviz());
  EXPECT_NE(text.str().find("\"all\" -> \"s\""), std::string::npos);
}

TEST_F(BuiltinsTest, CommentsAndBlankLinesAreSkipped) {
  run("# a comment\n\n   \nnew VectorSum s # trailing comment\n\tset s.a [1](1) # [1](2)\r\n");
  EXPECT_EQ(valueOf<graph::Vector>("s.a"), (graph::Vector(1) << 1).finished());
}

// The paper's section III-B, with the test plugin's classes standing for FeatureGeneric, Task
// and SOT: the words of each line are the paper's.
TEST_F(BuiltinsTest, PaperSnippetsRunAsWritten) {
  run("new AllTypes dyn\n"
      "new AllTypes featureCom\n"
      "plug dyn.vectorOut featureCom.vectorIn\n"
      "new AllTypes featureComDes\n"
      "set featureComDes.vectorIn [3](0,-0,0.64)\n"
      "set featureCom.ref featureComDes\n"
      "pool.help\n");
  const graph::Vector com = valueOf<graph::Vector>("featureComDes.vectorIn");
  ASSERT_EQ(com.size(), 3);
  EXPECT_EQ(com[0], 0.0);
  EXPECT_EQ(com[1], 0.0);
  EXPECT_TRUE(std::signbit(com[1]));
  EXPECT_EQ(com[2], 0.64);
  EXPECT_EQ(valueOf<graph::EntityRef>("featureCom.ref").entity, engine.pool().find("featureComDes"));
  EXPECT_EQ(engine.pool().signal("featureCom.vectorIn").source(), &engine.pool().signal("dyn.vectorOut"));
  // The value is the rest of the line: blanks inside a literal are allowed.
  run("set featureComDes.vectorIn [3]( 0, -0 , 0.64 )");
  EXPECT_EQ(valueOf<graph::Vector>("featureComDes.vectorIn"), com);
}

// What a coshell may answer again without running the text (a description), or may carry its
// answers over (a read), judged by the text's least harmless line.
TEST_F(BuiltinsTest, EffectOfATextIsThatOfItsLeastHarmlessLine) {
  run("new VectorSum s");
  for (const char* text : {"help", "help s", "help s.help", "  help new # why\n\n", "pool.list", "s.help",
                           "s.signals\npool.graph", "# nothing", ""}) {
    EXPECT_EQ(interpreter.effectOf(text), graph::Effect::Describes) << text;
  }
  for (const char* text : {"get s.out", "s.print", "engine.time", "engine.dt", "pool.list\nget s.out\nhelp"}) {
    EXPECT_EQ(interpreter.effectOf(text), graph::Effect::Reads) << text;
  }
  for (const char* text : {"engine.dt 0.01", "pool.list\nnew VectorSum t", "destroy s", "run x.sot", "compute s.out",
                           "nobody.help", "s.nothing", "help \"unterminated", "s", "set s.a [1](1)\nhelp"}) {
    EXPECT_EQ(interpreter.effectOf(text), graph::Effect::Changes) << text;
  }
}

}  // namespace
}  // namespace sot::script::test
