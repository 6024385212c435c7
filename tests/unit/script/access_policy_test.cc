// The access policy seen from scripts: what a coshell client (operator or observer) may read,
// write and load, checked on the file system, and what the process's own scripts still may.
#include <sot/graph/access_policy.hh>

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "script_fixture.hh"

namespace sot::script::test {
namespace {

namespace fs = std::filesystem;

class AccessPolicyTest : public ScriptTest {
 protected:
  AccessPolicyTest() {
    fs::create_directories(folder.path() / "allowed" / "out");
    fs::create_directories(folder.path() / "elsewhere");
    graph::AccessPolicy policy = graph::AccessPolicy::clientDefaults(folder.path() / "allowed");
    engine.setAccessPolicy(std::move(policy));
    run("loadPlugin sot-test-entities\nnew AllTypes producer");
  }

  // Runs `text` for `caller` and returns its output, or "error: what()".
  std::string as(graph::Caller caller, const std::string& text) {
    const graph::Engine::CallerScope scope(engine, caller);
    try {
      return interpreter.runText(text, "<coshell>");
    } catch (const std::exception& error) {
      return std::string("error: ") + error.what();
    }
  }
  std::string operatorRuns(const std::string& text) { return as(graph::Caller::Operator, text); }
  std::string observerRuns(const std::string& text) { return as(graph::Caller::Observer, text); }
  std::string path(const std::string& relative) const { return (folder.path() / relative).string(); }

  TemporaryFolder folder;
};

TEST_F(AccessPolicyTest, AnOperatorWritesOnlyUnderTheAllowedDirectories) {
  EXPECT_EQ(operatorRuns("pool.writegraph " + path("allowed/out/graph.dot")), "");
  EXPECT_TRUE(fs::is_regular_file(path("allowed/out/graph.dot")));

  const std::string refused = operatorRuns("pool.writegraph " + path("elsewhere/graph.dot"));
  EXPECT_NE(refused.find("pool.writegraph: '" + path("elsewhere/graph.dot") +
                         "' is outside the directories a client may write (" + path("allowed/out")),
            std::string::npos)
      << refused;
  // Not out/ itself: the working directory is for reading.
  EXPECT_NE(operatorRuns("pool.writegraph " + path("allowed/graph.dot")).find("outside"), std::string::npos);
  // Neither by climbing out of an allowed directory...
  EXPECT_NE(operatorRuns("pool.writegraph " + path("allowed/out/../../elsewhere/up.dot")).find("outside"),
            std::string::npos);
  // ...nor through a link placed inside it.
  fs::create_directory_symlink(folder.path() / "elsewhere", folder.path() / "allowed" / "out" / "link");
  EXPECT_NE(operatorRuns("pool.writegraph " + path("allowed/out/link/graph.dot")).find("outside"), std::string::npos);
  EXPECT_TRUE(fs::is_empty(folder.path() / "elsewhere")) << "nothing may be written outside the allowed directories";

  // The process's own scripts are not bound by the policy.
  EXPECT_EQ(run("pool.writegraph " + path("elsewhere/mine.dot")), "");
  EXPECT_TRUE(fs::is_regular_file(path("elsewhere/mine.dot")));
}

TEST_F(AccessPolicyTest, AnOperatorRunsOnlyScriptsUnderTheAllowedDirectories) {
  folder.write("allowed/set.sot", "set producer.doubleIn 7\n");
  folder.write("elsewhere/set.sot", "set producer.doubleIn 9\n");
  EXPECT_EQ(operatorRuns("run " + path("allowed/set.sot")), "");
  EXPECT_DOUBLE_EQ(valueOf<double>("producer.doubleIn"), 7.0);
  EXPECT_NE(operatorRuns("run " + path("elsewhere/set.sot"))
                .find("run: '" + path("elsewhere/set.sot") + "' is outside the directories a client may read"),
            std::string::npos);
  EXPECT_DOUBLE_EQ(valueOf<double>("producer.doubleIn"), 7.0);
  // An allowed script cannot include one from elsewhere either.
  folder.write("allowed/include.sot", "run ../elsewhere/set.sot\n");
  EXPECT_NE(operatorRuns("run " + path("allowed/include.sot")).find("outside"), std::string::npos);
  EXPECT_DOUBLE_EQ(valueOf<double>("producer.doubleIn"), 7.0);
}

TEST_F(AccessPolicyTest, PluginsLoadByNameOnlyUnlessTheirDirectoryIsAllowed) {
  EXPECT_EQ(operatorRuns("loadPlugin sot-test-entities"), "");
  const std::string refused = operatorRuns("loadPlugin " + path("elsewhere/evil.so"));
  EXPECT_NE(refused.find("loadPlugin: a client loads plugins by name"), std::string::npos) << refused;

  graph::AccessPolicy policy = graph::AccessPolicy::clientDefaults(folder.path() / "allowed");
  policy.allowPluginPath(folder.path() / "allowed" / "plugins");
  engine.setAccessPolicy(std::move(policy));
  EXPECT_NE(operatorRuns("loadPlugin " + path("elsewhere/evil.so")).find("outside the directories a client may load"),
            std::string::npos);
  // Inside the allowed directory the loader is asked, and says the file is not there.
  EXPECT_NE(operatorRuns("loadPlugin " + path("allowed/plugins/none.so")).find("no file"), std::string::npos);
}

TEST_F(AccessPolicyTest, AnObserverReadsAndChangesNothing) {
  run("set producer.doubleIn 3");
  const std::string before = graphState();
  EXPECT_EQ(observerRuns("get producer.doubleIn"), "3\n");
  EXPECT_NE(observerRuns("pool.list").find("producer (AllTypes)"), std::string::npos);
  EXPECT_NE(observerRuns("help").find("Commands:"), std::string::npos);
  EXPECT_NE(observerRuns("producer.help").find("AllTypes 'producer'"), std::string::npos);
  EXPECT_EQ(observerRuns("engine.dt"), "0.005\n");

  for (const std::string& change :
       {std::string("set producer.doubleIn 4"), std::string("new AllTypes other"), std::string("destroy producer"),
        std::string("engine.dt 0.01"), std::string("unplug producer.doubleIn"),
        std::string("loadPlugin sot-test-entities"), std::string("compute producer.doubleOut"),
        std::string("pool.writegraph ") + path("allowed/out/observed.dot")}) {
    const std::string refused = observerRuns(change);
    EXPECT_NE(refused.find("an observer only reads"), std::string::npos) << change << ": " << refused;
  }
  EXPECT_EQ(graphState(), before);
  EXPECT_FALSE(fs::exists(path("allowed/out/observed.dot")));
  EXPECT_DOUBLE_EQ(engine.dt(), 0.005);
  // The same lines from an operator are applied.
  EXPECT_EQ(operatorRuns("set producer.doubleIn 4\nengine.dt 0.01"), "0.01\n");
  EXPECT_DOUBLE_EQ(valueOf<double>("producer.doubleIn"), 4.0);
}

TEST_F(AccessPolicyTest, ThePolicyDescribesItself) {
  graph::AccessPolicy policy = graph::AccessPolicy::clientDefaults(folder.path() / "allowed");
  policy.allowWrite(folder.path() / "logs");
  EXPECT_EQ(policy.describe(), "read: " + path("allowed") + "\nwrite: " + path("allowed/out") + ", " + path("logs") +
                                   "\nplugins: by name from the plugin directories\n");
}

}  // namespace
}  // namespace sot::script::test
