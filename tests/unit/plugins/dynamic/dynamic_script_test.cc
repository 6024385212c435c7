// Dynamic driven from the script language, as the paper's scripts do.
#include <sot/graph/value_text.hh>
#include <sot/script/interpreter.hh>

#include "dynamic_fixture.hh"

namespace sot::dynamic::test {
namespace {

TEST(DynamicScriptTest, PaperScriptGivesTheAnklesAndReadsBackThroughGet) {
  graph::Engine engine;
  script::Interpreter interpreter(engine);
  interpreter.runText(
      "loadPlugin sot-dynamic\n"
      "new Dynamic dyn2\n"
      "dyn2.load hrp2\n"
      "dyn2.createOpPoint rleg 6\n"
      "dyn2.createOpPoint lleg 12\n"
      "set dyn2.position [36](0,0,0.6487,0,0,0, 0,0,-0.453786,0.872665,-0.418879,0, "
      "0,0,-0.453786,0.872665,-0.418879,0, 0,0,0,0, 0.261799,-0.17453,0,-0.523599,0,0,0.1, "
      "0.261799,0.17453,0,-0.523599,0,0,0.1)\n",
      "paper.sot");
  graph::Entity& dyn = engine.pool().get("dyn2");
  const auto rleg = std::get<graph::Homogeneous>(dyn.signal("rleg").read(engine.time()));
  const auto lleg = std::get<graph::Homogeneous>(dyn.signal("lleg").read(engine.time()));
  EXPECT_NEAR(rleg(2, 3), 0.105, 1e-3);
  EXPECT_NEAR(lleg(2, 3), 0.105, 1e-3);
  EXPECT_NEAR(rleg(1, 3), -lleg(1, 3), 1e-9);
  EXPECT_LT(rleg(1, 3), 0.0);
  // `get` prints the literal syntax that `set` reads back.
  std::string printed = interpreter.runText("get dyn2.com\n");
  while (!printed.empty() && printed.back() == '\n') printed.pop_back();
  const auto com = std::get<graph::Vector>(dyn.signal("com").read(engine.time()));
  EXPECT_EQ(std::get<graph::Vector>(graph::parseValue(graph::SignalType::Vector, printed, &engine.pool())), com)
      << printed;
}

TEST(DynamicScriptTest, ErrorsCarryTheLineAndLeaveTheGraphUsable) {
  graph::Engine engine;
  script::Interpreter interpreter(engine);
  interpreter.runText("loadPlugin sot-dynamic\nnew Dynamic dyn\ndyn.load hrp2\n", "init.sot");
  std::string message;
  try {
    interpreter.runText("dyn.createOpPoint rleg 6\ndyn.createOpPoint lleg RLEG_JOIN5\n", "ops.sot");
  } catch (const script::ScriptError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("ops.sot:2: "), std::string::npos) << message;
  EXPECT_NE(message.find("unknown joint or frame 'RLEG_JOIN5'"), std::string::npos) << message;
  EXPECT_NE(message.find("did you mean 'RLEG_JOINT5'"), std::string::npos) << message;
  EXPECT_NE(engine.pool().get("dyn").findSignal("Jrleg"), nullptr);
  EXPECT_EQ(engine.pool().get("dyn").findSignal("lleg"), nullptr);
  message.clear();
  try {
    interpreter.runText("set dyn.position [2](0,0)\nget dyn.com\n", "bad.sot");
  } catch (const script::ScriptError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("bad.sot:2: "), std::string::npos) << message;
  EXPECT_NE(message.find("dyn.position has 2 entries"), std::string::npos) << message;
  EXPECT_EQ(interpreter.runText("dyn.destroyOpPoint rleg\n"), "");
  EXPECT_EQ(engine.pool().get("dyn").findSignal("rleg"), nullptr);
}

}  // namespace
}  // namespace sot::dynamic::test
