// Tab completion of the last word: builtins, entities, ENTITY.signal, ENTITY.command, classes.
#include "script_fixture.hh"

namespace sot::script::test {
namespace {

using Words = std::vector<std::string>;

class CompletionTest : public ScriptTest {
 protected:
  void SetUp() override {
    run("loadPlugin sot-test-entities\nnew VectorSum featureCom\nnew VectorSource featureComDes");
  }
};

TEST_F(CompletionTest, FirstWordIsABuiltinOrAnEntity) {
  EXPECT_EQ(interpreter.complete("s"), (Words{"set"}));
  EXPECT_EQ(interpreter.complete("un"), (Words{"unloadPlugin", "unplug"}));
  EXPECT_EQ(interpreter.complete("feat"), (Words{"featureCom.", "featureComDes."}));
  EXPECT_EQ(interpreter.complete("po"), (Words{"pool."}));
  const Words all = interpreter.complete("");
  for (const std::string& b : Interpreter::builtins()) {
    EXPECT_NE(std::find(all.begin(), all.end(), b), all.end()) << b;
  }
}

TEST_F(CompletionTest, EntityCommands) {
  EXPECT_EQ(interpreter.complete("pool.l"),
            (Words{"pool.list", "pool.listClasses", "pool.listFeature", "pool.listTask"}));
  EXPECT_EQ(interpreter.complete("featureCom.c"), (Words{"featureCom.computations"}));
  EXPECT_EQ(interpreter.complete("nobody.h"), Words{});
}

TEST_F(CompletionTest, SignalsAfterSignalBuiltins) {
  EXPECT_EQ(interpreter.complete("get featureCom."), (Words{"featureCom.a", "featureCom.b", "featureCom.sum"}));
  // set and unplug take inputs only; plug takes any source, then an input.
  EXPECT_EQ(interpreter.complete("set featureCom."), (Words{"featureCom.a", "featureCom.b"}));
  EXPECT_EQ(interpreter.complete("unplug featureComDes."), (Words{"featureComDes.value"}));
  EXPECT_EQ(interpreter.complete("plug featureComDes.o"), (Words{"featureComDes.out"}));
  EXPECT_EQ(interpreter.complete("plug featureComDes.out featureCom."), (Words{"featureCom.a", "featureCom.b"}));
  EXPECT_EQ(interpreter.complete("get featureComD"), (Words{"featureComDes."}));
}

TEST_F(CompletionTest, ClassesEntitiesAndPlugins) {
  EXPECT_EQ(interpreter.complete("new Vector"), (Words{"VectorSource", "VectorSum"}));
  EXPECT_EQ(interpreter.complete("destroy "), (Words{"featureCom", "featureComDes"}));
  EXPECT_EQ(interpreter.complete("unloadPlugin s"), (Words{"sot-test-entities"}));
  const Words plugins = interpreter.complete("loadPlugin sot-test");
  EXPECT_NE(std::find(plugins.begin(), plugins.end(), "sot-test-entities"), plugins.end());
  EXPECT_EQ(interpreter.complete("featureCom.help featureComD"), (Words{"featureComDes"}));
  EXPECT_EQ(interpreter.complete("help pl"), (Words{"plug"}));
}

TEST_F(CompletionTest, RunCompletesFiles) {
  TemporaryFolder folder;
  folder.write("walk.sot", "");
  folder.write("scripts/init.sot", "");
  const std::string dir = folder.path().string();
  EXPECT_EQ(interpreter.complete("run " + dir + "/w"), (Words{dir + "/walk.sot"}));
  EXPECT_EQ(interpreter.complete("run " + dir + "/s"), (Words{dir + "/scripts/"}));
}

}  // namespace
}  // namespace sot::script::test
