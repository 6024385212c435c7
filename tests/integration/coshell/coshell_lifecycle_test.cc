// Registration in the naming service across starts, restarts and shutdowns of sot-server.
#include "sot_server_process.hh"

#include <sot/client/coshell_client.hh>
#include <sot/coshell/naming.hh>
#include <sot/coshell/orb.hh>

#include <gtest/gtest.h>

#include <fstream>
#include <thread>

namespace sot::testing {
namespace {

using client::ConnectionError;
using client::CoshellClient;

bool isBound(const std::string& name) {
  CORBA::ORB_var orb = coshell::initOrb(clientOptions(name).orbArguments);
  CosNaming::NamingContext_var root = coshell::namingRoot(orb, sharedNamingService().corbaname());
  try {
    coshell::resolveName(root, coshell::parseNamePath(name));
    return true;
  } catch (const coshell::CorbaError&) {
    return false;
  }
}

TEST(CoshellLifecycle, SigtermAndSigintUnregisterTheNameAndExitWithZero) {
  for (const int signal : {SIGTERM, SIGINT}) {
    const std::string name = "life/stop" + std::to_string(signal);
    SotServerProcess server(name);
    EXPECT_TRUE(isBound(name));
    CoshellClient client(clientOptions(name));
    EXPECT_EQ(client.runAndRead("engine.dt"), "0.005\n");
    server.process().sendSignal(signal);
    EXPECT_EQ(server.process().wait(std::chrono::seconds(10)), 0) << server.process().output();
    EXPECT_FALSE(isBound(name)) << "signal " << signal;
  }
}

TEST(CoshellLifecycle, TheClientReconnectsToARestartedServer) {
  const std::string name = "life/restart";
  auto server = std::make_unique<SotServerProcess>(name);
  CoshellClient client(clientOptions(name, std::chrono::seconds(20)));
  client.runAndRead("new VectorSource first");
  EXPECT_EQ(client.reconnections(), 0);
  server->process().sendSignal(SIGTERM);
  ASSERT_EQ(server->process().wait(std::chrono::seconds(10)), 0);
  server.reset();

  // While it is away, a client that does not wait says where it looked.
  CoshellClient impatient(clientOptions(name, std::chrono::milliseconds(0)));
  try {
    impatient.runAndRead("pool.list");
    FAIL() << "no server: the call must fail";
  } catch (const ConnectionError& error) {
    EXPECT_NE(std::string(error.what()).find(sharedNamingService().corbaname()), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find(name), std::string::npos) << error.what();
  }

  // A call made while the server is down returns once it is back.
  std::unique_ptr<SotServerProcess> restarted;
  std::thread restart([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    restarted = std::make_unique<SotServerProcess>(name);
  });
  const std::string list = client.runAndRead("pool.list");
  restart.join();
  EXPECT_EQ(list.find("first"), std::string::npos) << "a new server has a new graph: " << list;
  EXPECT_GE(client.reconnections(), 1);
  EXPECT_EQ(client.runAndRead("new VectorSource second\nsecond.computations"), "0\n");
}

TEST(CoshellLifecycle, AServerThatDiedIsReplacedByTheNextOne) {
  const std::string name = "life/killed";
  auto server = std::make_unique<SotServerProcess>(name);
  CoshellClient client(clientOptions(name));
  client.runAndRead("new VectorSource old");
  server->process().sendSignal(SIGKILL);
  server->process().wait(std::chrono::seconds(10));
  EXPECT_TRUE(isBound(name)) << "a killed server cannot unregister";
  server = std::make_unique<SotServerProcess>(name);
  // Creating a signal is safe to repeat, so this call is sent again to the new server.
  EXPECT_EQ(client.createOutputVectorSignal("fresh"), 0);
  EXPECT_EQ(client.runAndRead("pool.list").find("old"), std::string::npos);
  EXPECT_GE(client.reconnections(), 1);
  server->process().sendSignal(SIGTERM);
  EXPECT_EQ(server->process().wait(std::chrono::seconds(10)), 0);
  EXPECT_FALSE(isBound(name));
}

TEST(CoshellLifecycle, AnOlderServerStoppingLeavesTheNewerOnesName) {
  const std::string name = "life/two";
  SotServerProcess older(name);
  SotServerProcess newer(name);
  CoshellClient client(clientOptions(name));
  client.runAndRead("new VectorSource onTheNewer");
  older.process().sendSignal(SIGTERM);
  EXPECT_EQ(older.process().wait(std::chrono::seconds(10)), 0);
  EXPECT_TRUE(isBound(name));
  CoshellClient later(clientOptions(name));
  EXPECT_NE(later.runAndRead("pool.list").find("onTheNewer"), std::string::npos);
  newer.process().sendSignal(SIGTERM);
  EXPECT_EQ(newer.process().wait(std::chrono::seconds(10)), 0);
  EXPECT_FALSE(isBound(name));
}

TEST(CoshellLifecycle, AServerWithoutNamingServiceSaysWhichItTried) {
  const std::string nowhere = "127.0.0.1:" + std::to_string(freeLoopbackPort());
  ChildProcess server({binary("bin/sot-server"), "--naming", nowhere});
  EXPECT_EQ(server.wait(std::chrono::seconds(20)), 1) << server.output();
  EXPECT_NE(server.output().find("corbaname::" + nowhere), std::string::npos) << server.output();
}

TEST(CoshellLifecycle, TheStartScriptBuildsTheGraphBeforeClientsCome) {
  TemporaryDirectory folder;
  const std::string script = (folder.path() / "start.sot").string();
  std::ofstream(script) << "new VectorSource fromScript\nset fromScript.value [2](5,6)\nengine.dt\n";
  const std::string name = "life/script";
  SotServerProcess server(name, {"--script", script, "--dt", "0.01"});
  EXPECT_NE(server.process().output().find("0.01\n"), std::string::npos)
      << "what the script printed: " << server.process().output();
  CoshellClient client(clientOptions(name));
  EXPECT_EQ(client.readVector("fromScript.out"), (std::vector<double>{5, 6}));
  EXPECT_EQ(client.runAndRead("engine.dt"), "0.01\n");
  server.process().sendSignal(SIGTERM);
  EXPECT_EQ(server.process().wait(std::chrono::seconds(10)), 0);
}

TEST(CoshellLifecycle, ABadCommandLineIsRefused) {
  ChildProcess badNaming({binary("bin/sot-server"), "--naming", "localhost"});
  EXPECT_EQ(badNaming.wait(std::chrono::seconds(10)), 2) << badNaming.output();
  ChildProcess badScript(
      {binary("bin/sot-server"), "--naming", sharedNamingService().hostPort(), "--script", "/no/such.sot"});
  EXPECT_EQ(badScript.wait(std::chrono::seconds(10)), 1) << badScript.output();
  ChildProcess help({binary("bin/sot-server"), "--help"});
  EXPECT_EQ(help.wait(std::chrono::seconds(10)), 0);
  EXPECT_NE(help.output().find("--naming"), std::string::npos);
}

}  // namespace
}  // namespace sot::testing
