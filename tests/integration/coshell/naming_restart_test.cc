// omniNames killed and started again on the same port with no data: the servers bind their names
// again and the clients find them, within 2 s.
#include "../common/corba_processes.hh"

#include <sot/client/coshell_client.hh>
#include <sot/coshell/naming.hh>
#include <sot/coshell/orb.hh>
#include <sot/coshell/orb_arguments.hh>

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

namespace sot::testing {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr auto kBackWithin = 2s;

// One for the tests of this binary: the ORB of a process knows one naming service.
NamingService& sharedNamingService() {
  static NamingService naming;
  return naming;
}

// This process's view of the naming service.
class NamesClient {
 public:
  NamesClient()
      : args_(coshell::splitOrbArguments({"test", "--naming", sharedNamingService().hostPort()},
                                         coshell::OrbRole::Client)),
        orb_(coshell::initOrb(args_.orb)) {}

  // Bound, to an object that answers.
  bool resolves(const std::string& name) {
    try {
      CosNaming::NamingContext_var root = coshell::namingRoot(orb_, args_.namingService);
      CORBA::Object_var object = coshell::findName(root, coshell::parseNamePath(name));
      return !CORBA::is_nil(object) && !object->_non_existent();
    } catch (const coshell::CorbaError&) {
      return false;
    } catch (const CORBA::Exception&) {
      return false;
    }
  }
  bool allResolveBefore(const std::vector<std::string>& names, Clock::time_point deadline) {
    while (!std::ranges::all_of(names, [&](const std::string& name) { return resolves(name); })) {
      if (Clock::now() >= deadline) return false;
      std::this_thread::sleep_for(20ms);
    }
    return true;
  }
  client::CoshellClient coshell(const std::string& name) {
    return client::CoshellClient({.orbArguments = args_.orb,
                                  .namingService = args_.namingService,
                                  .namePath = coshell::parseNamePath(name),
                                  .ior = {},
                                  .reconnectTimeout = kBackWithin});
  }

 private:
  coshell::OrbArguments args_;
  CORBA::ORB_var orb_;
};

std::unique_ptr<ChildProcess> startServer(const NamingService& naming, const std::string& program,
                                          std::vector<std::string> arguments = {}) {
  std::vector<std::string> argv{binary("bin/" + program), "--naming", naming.hostPort()};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  auto process = std::make_unique<ChildProcess>(argv);
  if (!process->waitForOutput(program + ": serving", 20s)) {
    throw std::runtime_error(program + " did not start:\n" + process->output());
  }
  return process;
}

std::size_t occurrences(const std::string& text, const std::string& part) {
  std::size_t count = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + part.size())) ++count;
  return count;
}

// The line comes right after the binding it reports: it may still be on its way.
bool saidOnce(ChildProcess& process, const std::string& line) {
  return process.waitForOutput(line, 1s) && occurrences(process.output(), line) == 1;
}

long millisecondsSince(Clock::time_point start) {
  return static_cast<long>(std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - start).count());
}

TEST(NamingRestart, TheServersRegisterAgainAndTheClientsFindThemWithinTwoSeconds) {
  NamingService& naming = sharedNamingService();
  auto server = startServer(naming, "sot-server");
  auto planner = startServer(naming, "sot-planner");
  ChildProcess simulator({binary("bin/sot-simulator"), "--naming", naming.hostPort(), "--realtime"});
  NamesClient names;
  const std::vector<std::string> all{"sot/coshell", "sot/planner", "sot/DynamicsSimulator"};
  ASSERT_TRUE(names.allResolveBefore(all, Clock::now() + 30s)) << simulator.output();
  client::CoshellClient connected = names.coshell("sot/coshell");
  const std::string timeBefore = connected.runAndRead("engine.time");

  naming.restart();
  const Clock::time_point restarted = Clock::now();
  // A client started now finds nothing at first: it waits for the name (coshell --wait, 2 s).
  ChildProcess shell({binary("bin/coshell"), "--naming", naming.hostPort(), "-c", "engine.time"});
  const bool allBack = names.allResolveBefore(all, restarted + kBackWithin);
  const long namesBackAfter = millisecondsSince(restarted);
  const int shellStatus =
      shell.wait(std::chrono::duration_cast<std::chrono::milliseconds>(restarted + kBackWithin - Clock::now() + 100ms));
  const long shellAnsweredAfter = millisecondsSince(restarted);
  std::cout << "names bound again " << namesBackAfter << " ms after the restart, coshell answered after "
            << shellAnsweredAfter << " ms" << std::endl;

  for (const std::string& name : all) EXPECT_TRUE(names.resolves(name)) << name;
  EXPECT_TRUE(allBack) << namesBackAfter << " ms";
  ASSERT_EQ(shellStatus, 0) << shell.output();
  EXPECT_LE(shellAnsweredAfter, std::chrono::milliseconds(kBackWithin).count() + 100);
  EXPECT_GT(std::stoll(shell.output()), std::stoll(timeBefore)) << "the ticks go on: " << shell.output();
  // A client that had the server keeps it: the naming service restarting changed nothing for it.
  EXPECT_NO_THROW(connected.runAndRead("engine.time"));
  EXPECT_EQ(connected.reconnections(), 0);

  const std::string at = " in the naming service at " + naming.corbaname();
  EXPECT_TRUE(saidOnce(*server, "re-registered sot/coshell" + at)) << server->output();
  EXPECT_TRUE(saidOnce(*planner, "re-registered sot/planner" + at)) << planner->output();
  EXPECT_TRUE(saidOnce(simulator, "re-registered sot/DynamicsSimulator" + at)) << simulator.output();

  // Stopping after a re-registration still unbinds the name, promptly.
  planner->sendSignal(SIGTERM);
  EXPECT_EQ(planner->wait(2s), 0) << planner->output();
  EXPECT_FALSE(names.resolves("sot/planner"));
  server->sendSignal(SIGTERM);
  EXPECT_EQ(server->wait(5s), 0) << server->output();
  EXPECT_FALSE(names.resolves("sot/coshell"));
  simulator.sendSignal(SIGTERM);
  EXPECT_EQ(simulator.wait(5s), 0) << simulator.output();
  EXPECT_FALSE(names.resolves("sot/DynamicsSimulator"));
}

TEST(NamingRestart, ANamingServiceAwayForAWhileCostsOneLineAndTheNameComesBack) {
  NamingService& naming = sharedNamingService();
  auto planner = startServer(naming, "sot-planner", {"--name", "away/planner"});
  naming.restart(2s);  // four checks while it is away
  const Clock::time_point restarted = Clock::now();
  NamesClient names;
  EXPECT_TRUE(names.allResolveBefore({"away/planner"}, restarted + kBackWithin));
  EXPECT_EQ(occurrences(planner->output(), "lost the naming service"), 1u) << planner->output();
  EXPECT_TRUE(saidOnce(*planner, "re-registered away/planner")) << planner->output();
}

TEST(NamingRestart, ANameTakenByANewerServerIsLeftToIt) {
  NamingService& naming = sharedNamingService();
  auto older = startServer(naming, "sot-planner", {"--name", "two/planner"});
  auto newer = startServer(naming, "sot-planner", {"--name", "two/planner"});
  EXPECT_TRUE(older->waitForOutput("two/planner names another object", 2s)) << older->output();
  naming.restart();
  NamesClient names;
  EXPECT_TRUE(names.allResolveBefore({"two/planner"}, Clock::now() + kBackWithin));
  EXPECT_TRUE(newer->waitForOutput("re-registered two/planner", kBackWithin)) << newer->output();
  std::this_thread::sleep_for(1s);  // two more checks: the older one does not take the name back
  EXPECT_EQ(older->output().find("re-registered"), std::string::npos) << older->output();
  older->sendSignal(SIGTERM);
  EXPECT_EQ(older->wait(2s), 0) << older->output();
  EXPECT_TRUE(names.resolves("two/planner")) << "the older one unbinds only its own object";
}

}  // namespace
}  // namespace sot::testing
