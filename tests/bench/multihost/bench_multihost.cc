// bench_multihost: the coshell across the three test hosts' link beside loopback, same run, and
// how soon the decision server notices a cut link and recovers. Needs root (network namespaces);
// says why and stops otherwise.
//   runAndRead and readVector: the Python client (measure_calls.py) on the robot host itself
//   (loopback) and on the operator host (across the link), 2000 calls each, median and p99;
//   the decision server (--call-timeout 2) polling the walk when the planning host's link is cut
//   for 3 s: from the cut to its "trying again", from the link back to "the coshell answers again".
#include "../../scenario/multihost/test_hosts.hh"

#include <source_tree.hh>

#include <cstdio>
#include <sstream>
#include <thread>

namespace {

using namespace std::chrono_literals;
using sot::testing::binary;
using sot::testing::ChildProcess;
using sot::testing::TestHosts;
using Clock = std::chrono::steady_clock;

using sot::test::sourceTreePath;

struct CallTimes {
  double runP50 = 0, runP99 = 0, readP50 = 0, readP99 = 0;
};

CallTimes measureFrom(const TestHosts& hosts, TestHosts::Host host, const std::string& naming) {
  ChildProcess python(hosts.on(host, {"/usr/bin/env", "PYTHONPATH=" + std::string(SOT_PYTHON_DIR), "/usr/bin/python3",
                                      sourceTreePath("tests/bench/multihost/measure_calls.py"), naming}));
  if (python.wait(300s) != 0) throw std::runtime_error("measure_calls.py: " + python.output());
  CallTimes times;
  std::istringstream(python.output()) >> times.runP50 >> times.runP99 >> times.readP50 >> times.readP99;
  return times;
}

// Seconds until `text` is in the process's output (polled every 5 ms), or -1 after `timeout`.
double secondsUntil(ChildProcess& process, const std::string& text, Clock::time_point from,
                    std::chrono::seconds timeout) {
  while (process.output().find(text) == std::string::npos) {
    if (Clock::now() - from > timeout) return -1;
    std::this_thread::sleep_for(5ms);
  }
  return std::chrono::duration<double>(Clock::now() - from).count();
}

int run() {
  TestHosts hosts;
  if (!hosts.available()) {
    std::printf("bench_multihost: not measured: %s\n", hosts.why().c_str());
    return 0;
  }
  const std::string robot = TestHosts::address(TestHosts::kRobot);
  const std::string naming = robot + ":2809";
  sot::testing::TemporaryDirectory directory;
  ChildProcess omniNames(
      hosts.on(TestHosts::kRobot, {"/usr/bin/omniNames", "-start", "2809", "-always", "-datadir",
                                   directory.path().string(), "-ORBendPoint", "giop:tcp:" + robot + ":2809"}));
  while (!sot::testing::listening(omniNames.pid(), 2809)) std::this_thread::sleep_for(20ms);
  ChildProcess simulator(
      hosts.on(TestHosts::kRobot,
               {binary("bin/sot-simulator"), "--realtime", "--naming", naming, "--listen", robot, "--scene",
                sourceTreePath("simulator/scenes/case-study.scene"), "--controller",
                binary("lib/sot-openhrp-controller.so"), "--controller-option",
                "script=" + sourceTreePath("scripts/case-study.sot"), "--controller-option", "naming=" + naming}));

  const CallTimes loopback = measureFrom(hosts, TestHosts::kRobot, naming);
  const CallTimes link = measureFrom(hosts, TestHosts::kOperator, naming);
  std::printf("bench_multihost: the coshell from the robot host (loopback) and from the operator host (veth link)\n");
  std::printf(
      "  runAndRead get dyn.com loopback p50 %7.1f us p99 %7.1f us | link p50 %7.1f us p99 %7.1f us | ratio %.2fx\n",
      loopback.runP50, loopback.runP99, link.runP50, link.runP99, link.runP50 / loopback.runP50);
  std::printf(
      "  readVector dyn.com     loopback p50 %7.1f us p99 %7.1f us | link p50 %7.1f us p99 %7.1f us | ratio %.2fx\n",
      loopback.readP50, loopback.readP99, link.readP50, link.readP99, link.readP50 / loopback.readP50);

  const std::string planning = TestHosts::address(TestHosts::kPlanning);
  ChildProcess planner(
      hosts.on(TestHosts::kPlanning, {binary("bin/sot-planner"), "--naming", naming, "--listen", planning}));
  ChildProcess decision(hosts.on(
      TestHosts::kPlanning, {binary("bin/sot-decision"), "--naming", naming, "--listen", planning, "--call-timeout",
                             "2", "--person", "1.2,0,180", "--distance", "0.5", "--interaction-script",
                             sourceTreePath("scripts/interact.sot"), "--poll-period", "0.1"}));
  if (secondsUntil(decision, "PLANNING -> WALKING", Clock::now(), 60s) < 0)
    throw std::runtime_error("sot-decision: " + decision.output());
  std::this_thread::sleep_for(1s);
  const Clock::time_point cut = Clock::now();
  hosts.setLink(TestHosts::kPlanning, false);
  const double noticed = secondsUntil(decision, "trying again", cut, 30s);
  std::this_thread::sleep_until(cut + 3s);
  const Clock::time_point back = Clock::now();
  hosts.setLink(TestHosts::kPlanning, true);
  const double recovered = secondsUntil(decision, "the coshell answers again", back, 60s);
  std::printf(
      "  sot-decision (--call-timeout 2, polling every 0.1 s of robot time), the planning host's link cut for 3 s:\n");
  std::printf("    noticed %.2f s after the cut; answered again %.2f s after the link came back\n", noticed, recovered);
  return 0;
}

}  // namespace

int main() {
  setenv("SOT_BINARY_DIR", SOT_BUILD_DIR, 0);  // where binary() finds the programs
  try {
    return run();
  } catch (const std::exception& error) {
    std::fprintf(stderr, "bench_multihost: %s\n", error.what());
    return 1;
  }
}
