// A failing line: its message and position (through the include chain), the script stops
// there, and the graph is exactly as it was before that line.
#include "script_fixture.hh"

namespace sot::script::test {
namespace {

class FailingLinesTest : public ScriptTest {
 protected:
  void SetUp() override {
    run("loadPlugin sot-test-entities\n"
        "new AllTypes all\nnew VectorSum sum\nnew VectorSource src\nnew VectorSource featureCom\n"
        "set src.value [2](1,2)\nplug src.out sum.a\nset sum.b [2](3,4)\nset all.vectorIn [1](5)\n"
        "set all.ref sum\nset all.doubleIn 2.5\nset all.flagsIn 1100\nengine.tick 3");
  }

  // The line fails with a message containing `expected`, and changes nothing.
  void expectRefusedWithoutChange(const std::string& line, const std::string& expected) {
    SCOPED_TRACE(line);
    const std::string before = graphState();
    const std::string error = failure(line);
    EXPECT_EQ(error.rfind("test.sot:1: ", 0), 0u) << error;
    EXPECT_NE(error.find(expected), std::string::npos) << error;
    EXPECT_EQ(graphState(), before);
  }
};

TEST_F(FailingLinesTest, EveryBuiltinLeavesTheGraphAsItWas) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"loadPlugin no-such-plugin", "no plugin 'no-such-plugin'"},
      {"loadPlugin", "loadPlugin: expected 1 argument, got 0"},
      {"unloadPlugin sot-test-entities", "entities of its classes still exist"},
      {"unloadPlugin never-loaded", "is not loaded"},
      {"new VectorSun x", "did you mean 'VectorSum'"},
      {"new VectorSum sum", "already exists"},
      {"new VectorSum 9lives", "invalid entity name '9lives'"},
      {"new VectorSum", "new: expected 2 arguments, got 1 (usage: new CLASS NAME)"},
      {"new VectorSum a b", "new: expected 2 arguments, got 3"},
      {"destroy summ", "unknown entity 'summ' — did you mean 'sum'?"},
      {"destroy pool", "built in"},
      {"destroy engine", "built in"},
      {"plug src.out sum.c", "unknown signal 'c' of entity 'sum'"},
      {"plug src.ot sum.b", "did you mean 'out'?"},
      {"plug all.doubleOut sum.b", "the types differ"},
      {"plug sum.sum src.value", "close a cycle"},
      {"plug src.value sum.sum", "it is an output signal"},
      {"plug sum.sum", "plug: expected 2 arguments, got 1"},
      {"plug sumsum sum.b", "is not a signal: expected ENTITY.SIGNAL"},
      {"unplug sum.sum", "output signal"},
      {"unplug nobody.in", "unknown entity 'nobody'"},
      {"set all.vectorIn [3](1,2)", "expected 3 numbers, got 2"},
      {"set all.matrixIn [2,2]((1,2),(3))", "row 2 has 1 numbers, expected 2"},
      {"set all.vectorIn [2](1,nan)", "not a finite number"},
      {"set all.doubleIn 1e999", "not a finite number"},
      {"set all.doubleIn +-5", "'+-5' is not a finite number"},
      {"set all.intIn +-3", "bad int literal '+-3': expected a whole number"},
      {"all.scale +-2", "argument 1 (FACTOR): expected a number, got '+-2'"},
      {"set all.doubleIn", "set: expected at least 2 arguments, got 1"},
      {"set all.vectorOut [1](1)", "all.vectorOut is an output signal"},
      {"set all.ref featureCo", "did you mean 'featureCom'?"},
      {"set all.intIn 3000000000", "out of the range of an int"},
      {"set all.boolIn maybe", "expected true, false, 1 or 0"},
      {"set all.flagsIn 10201", "expected 0 or 1"},
      {"set all.homogeneousIn [4,4]((1,0,0,0),(0,1,0,0),(0,0,1,0),(0,0,1,1))", "the last row must be (0,0,0,1)"},
      {"set all.homogeneousIn [3,3]((1,0,0),(0,1,0),(0,0,1))", "expected a 4x4 matrix"},
      {"set all.stringIn \"unterminated", "missing closing quote"},
      {"get all.matrixIn", "all.matrixIn has no value"},
      {"get al.vectorIn", "did you mean 'all'?"},
      {"get all", "is not a signal"},
      {"compute all.nothing", "unknown signal 'nothing'"},
      {"compute sum.sum soon", "T must be a tick"},
      {"run no-such-file.sot", "cannot run 'no-such-file.sot': no such file"},
      {"run /", "not a regular file"},
      {"help nothing-like-this", "no command or entity"},
      {"help sett", "did you mean 'set'"},
      {"sett all.doubleIn 1", "unknown command 'sett' — did you mean 'set' or 'get'?"},
      {"all.fail", "failing on purpose"},
      {"all.scale abc", "argument 1 (FACTOR): expected a number, got 'abc'"},
      {"all.scael 2", "did you mean 'scale'?"},
      {"featureCo.help", "unknown entity 'featureCo' — did you mean 'featureCom'?"},
      {"all", "'all' is an entity, not a command"},
      {"all.echo \"open", "missing closing quote"},
  };
  for (const auto& [line, expected] : cases) expectRefusedWithoutChange(line, expected);
}

TEST_F(FailingLinesTest, TheScriptStopsAtTheFailingLine) {
  const std::string error = failure("set all.doubleIn 1\nset sum.b [2](0,0)\nget all.nope\nset all.doubleIn 99");
  EXPECT_EQ(error.rfind("test.sot:3: unknown signal 'nope' of entity 'all'", 0), 0u) << error;
  EXPECT_EQ(valueOf<double>("all.doubleIn"), 1.0);  // line 1 ran, line 4 did not
  EXPECT_EQ(valueOf<graph::Vector>("sum.b"), graph::Vector::Zero(2));
}

TEST_F(FailingLinesTest, WhatRanBeforeTheFailureIsInTheError) {
  try {
    interpreter.runText("get all.doubleIn\nget sum.sum\nall.fail", "test.sot");
    FAIL() << "no error";
  } catch (const ScriptError& e) {
    EXPECT_EQ(e.printed(), "2.5\n[2](4,6)\n");
    EXPECT_EQ(e.message(), "fail: failing on purpose");
    ASSERT_EQ(e.chain().size(), 1u);
    EXPECT_EQ(e.chain()[0].file, "test.sot");
    EXPECT_EQ(e.chain()[0].line, 3);
  }
}

TEST_F(FailingLinesTest, ErrorsCarryTheIncludeChain) {
  TemporaryFolder folder;
  folder.write("sub/deeper.sot", "# the failing script\nget featureCo.out\nnew VectorSum notReached\n");
  folder.write("sub/inner.sot", "set all.doubleIn 7\n\nrun deeper.sot\n");
  const std::string main = folder.write("main.sot", "set all.intIn 1\nrun sub/inner.sot\nset all.intIn 2\n");
  const std::string dir = folder.path().string();
  try {
    interpreter.runFile(main);
    FAIL() << "no error";
  } catch (const ScriptError& e) {
    EXPECT_EQ(std::string(e.what()), "in " + dir + "/main.sot:2 (run)\nin " + dir + "/sub/inner.sot:3 (run)\n" + dir +
                                         "/sub/deeper.sot:2: unknown entity 'featureCo' — did you mean 'featureCom'?");
    ASSERT_EQ(e.chain().size(), 3u);
    EXPECT_EQ(e.chain()[2].line, 2);
  }
  EXPECT_EQ(valueOf<int>("all.intIn"), 1);
  EXPECT_EQ(valueOf<double>("all.doubleIn"), 7.0);
  EXPECT_EQ(engine.pool().find("notReached"), nullptr);
}

TEST_F(FailingLinesTest, RecursiveRunIsRefusedWithTheChain) {
  TemporaryFolder folder;
  const std::string self = folder.write("self.sot", "set all.intIn 5\nrun self.sot\n");
  const std::string dir = folder.path().string();
  try {
    interpreter.runFile(self);
    FAIL() << "no error";
  } catch (const ScriptError& e) {
    EXPECT_EQ(std::string(e.what()), dir + "/self.sot:2: run: recursive inclusion of '" + dir + "/self.sot' (" + dir +
                                         "/self.sot -> " + dir + "/self.sot)");
  }
  folder.write("a.sot", "run b.sot\n");
  folder.write("b.sot", "\nrun ./a.sot\n");
  try {
    interpreter.runText("run " + dir + "/a.sot", "cmd");
    FAIL() << "no error";
  } catch (const ScriptError& e) {
    EXPECT_EQ(std::string(e.what()), "in cmd:1 (run)\nin " + dir + "/a.sot:1 (run)\n" + dir +
                                         "/b.sot:2: run: recursive inclusion of '" + dir + "/a.sot' (" + dir +
                                         "/a.sot -> " + dir + "/b.sot -> " + dir + "/a.sot)");
  }
  // Once a script has finished, running it again is no recursion.
  folder.write("once.sot", "set all.intIn 9\n");
  run("run " + dir + "/once.sot\nrun " + dir + "/once.sot");
  EXPECT_EQ(valueOf<int>("all.intIn"), 9);
}

TEST_F(FailingLinesTest, AMissingTopLevelFileNamesIt) {
  try {
    interpreter.runFile("/nonexistent/walk.sot");
    FAIL() << "no error";
  } catch (const ScriptError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/walk.sot: cannot run '/nonexistent/walk.sot': no such file");
  }
}

}  // namespace
}  // namespace sot::script::test
