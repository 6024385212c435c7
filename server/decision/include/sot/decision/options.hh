// What sot-decision was asked to do: where the servers are, where the person is, how the walk is
// watched and which script runs once it is over. Read by every state of the machine.
#pragma once

#include <sot/client/coshell_client.hh>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace sot::decision {

struct PersonPose {
  double x = 0, y = 0, yawDegrees = 0;
};

enum class FirstFoot { Auto, Right, Left };

struct MachineOptions {
  client::ClientOptions coshell;
  std::vector<std::string> orbArguments;  // the process's ORB, for the planner
  std::string namingService;              // for messages
  std::vector<std::string> plannerPath{"sot", "planner"};
  // Where the person stands and faces; when absent, read from personSignal [x y yaw(rad)].
  std::optional<PersonPose> person;
  std::string personSignal;
  double distance = 0.5;                         // m, waist to person at the end of the walk
  std::string robotStateSignal = "pg.position";  // [x y z roll pitch yaw …]: where the robot stands
  FirstFoot firstFoot = FirstFoot::Auto;
  std::string patternGenerator = "pg";
  double pollPeriod = 1.0;   // s of robot time between two readings of pg.inprocess
  double walkTimeout = 600;  // s of robot time after which a walk still in process is a failure
  std::string scriptPath;    // for messages
  std::string scriptText;    // the interaction script, sent whole so that it runs between two ticks
  // Walking together (--together): when the pull on the hands (the largest horizontal force of
  // pullSignals, wrenches [f; τ]) stays above pullThreshold for pullTime s of robot time,
  // INTERACTING runs this script (the files' texts, in order) and the machine walks with the
  // person. Empty: INTERACTING is final.
  std::vector<std::string> togetherPaths;
  std::string togetherText;
  std::vector<std::string> pullSignals{"taskForce.error", "taskForceLH.error"};
  double pullThreshold = 15;  // N
  double pullTime = 0.5;      // s
  std::chrono::milliseconds connectTimeout{10000};
  // How long the coshell may stay unreachable (a cut link, a restart) before the machine fails.
  std::chrono::milliseconds reconnectTimeout{60000};
};

}  // namespace sot::decision
