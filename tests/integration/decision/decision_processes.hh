// The case study's servers as child processes around one omniNames per test binary: a robot-less
// sot-server running the stand-in graph (robot.sot), sot-planner and sot-decision, each under
// names of its own, and CORBA clients of them.
#pragma once

#include "../common/corba_processes.hh"
#include "source_tree.hh"

#include <sot/client/coshell_client.hh>
#include <sot/coshell/naming.hh>
#include <sot/coshell/orb.hh>
#include <sot/coshell/orb_arguments.hh>

#include "Decision.hh"
#include "PathPlanner.hh"

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

namespace sot::testing {

inline NamingService& sharedNamingService() {
  static NamingService naming;
  return naming;
}

inline coshell::OrbArguments clientArguments() {
  return coshell::splitOrbArguments({"test", "--naming", sharedNamingService().hostPort()}, coshell::OrbRole::Client);
}

inline std::string fixture(const std::string& name) {
  return test::sourceTreePath("tests/integration/decision/" + name);
}

// A child process started with `--naming` and waited for until it prints "PROGRAM: serving".
inline std::unique_ptr<ChildProcess> startServer(const std::string& program, std::vector<std::string> arguments) {
  std::vector<std::string> argv{binary("bin/" + program), "--naming", sharedNamingService().hostPort()};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  auto process = std::make_unique<ChildProcess>(argv);
  if (!process->waitForOutput(program + ": serving", std::chrono::seconds(20))) {
    throw std::runtime_error(program + " did not start:\n" + process->output());
  }
  return process;
}

// The translation (x, y) of a homogeneous matrix as `get` prints it: [4,4]((r,r,r,x),(r,r,r,y),…).
inline std::pair<double, double> translationOf(const std::string& printed) {
  std::string body = printed.substr(printed.find("(("));
  for (char& c : body) {
    if (c == '(' || c == ')' || c == ',') c = ' ';
  }
  std::istringstream numbers(body);
  std::vector<double> values;
  for (double value; numbers >> value;) values.push_back(value);
  if (values.size() != 16) throw std::runtime_error("not a 4x4 matrix: " + printed);
  return {values[3], values[7]};
}

// pg's feet references: both feet `x` ahead of where the robot started, side by side.
inline void expectFeetSideBySideAt(client::CoshellClient& coshell, double x) {
  const auto [rightX, rightY] = translationOf(coshell.runAndRead("get pg.rightfootref"));
  const auto [leftX, leftY] = translationOf(coshell.runAndRead("get pg.leftfootref"));
  EXPECT_NEAR(rightX, x + 0.0095, 0.01);
  EXPECT_NEAR(leftX, x + 0.0095, 0.01);
  EXPECT_NEAR(rightY, -0.095, 0.01);
  EXPECT_NEAR(leftY, 0.095, 0.01);
}

inline client::CoshellClient coshellClient(const std::string& name) {
  const coshell::OrbArguments args = clientArguments();
  return client::CoshellClient({.orbArguments = args.orb,
                                .namingService = args.namingService,
                                .namePath = coshell::parseNamePath(name),
                                .ior = {},
                                .reconnectTimeout = std::chrono::seconds(5)});
}

inline CORBA::Object_var resolve(const std::string& name) {
  const coshell::OrbArguments args = clientArguments();
  CORBA::ORB_var orb = coshell::initOrb(args.orb);
  CosNaming::NamingContext_var root = coshell::namingRoot(orb, args.namingService);
  return coshell::resolveName(root, coshell::parseNamePath(name));
}

inline bool isBound(const std::string& name) {
  try {
    resolve(name);
    return true;
  } catch (const coshell::CorbaError&) {
    return false;
  }
}

inline Decision::DecisionServer_var decisionServer(const std::string& name) {
  CORBA::Object_var object = resolve(name);
  return Decision::DecisionServer::_narrow(object);
}

inline PathPlanner::Planner_var planner(const std::string& name) {
  CORBA::Object_var object = resolve(name);
  return PathPlanner::Planner::_narrow(object);
}

// Polls the status until `state` (or FAILED, which nothing leaves) or the timeout; the last one.
inline Decision::StatusReport waitForState(Decision::DecisionServer_ptr server, Decision::MachineState state,
                                           std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    Decision::StatusReport_var status = server->status();
    if (status->state == state || status->state == Decision::FAILED || std::chrono::steady_clock::now() >= deadline) {
      return status.in();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

inline std::vector<Decision::Transition> history(Decision::DecisionServer_ptr server) {
  Decision::TransitionSequence_var transitions = server->history();
  std::vector<Decision::Transition> out;
  for (CORBA::ULong i = 0; i < transitions->length(); ++i) out.push_back(transitions[i]);
  return out;
}

}  // namespace sot::testing
