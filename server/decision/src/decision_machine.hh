// The case study's decision (paper §IV-B): ask the planner for the footsteps to the person, send
// them to the pattern generator, read `pg.inprocess` every poll period of robot time, and once
// the walk is over run the interaction script (which removes taskLegs and pushes the force
// tasks) through the coshell. Any failure stops it in the FAILED state, with what failed.
#pragma once

#include "record.hh"

#include <sot/client/coshell_client.hh>

#include <chrono>
#include <optional>
#include <stop_token>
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
  double distance = 0.5;                     // m, waist to person at the end of the walk
  std::string robotStateSignal = "pg.position";  // [x y z roll pitch yaw …]: where the robot stands
  FirstFoot firstFoot = FirstFoot::Auto;
  std::string patternGenerator = "pg";
  double pollPeriod = 1.0;  // s of robot time between two readings of pg.inprocess
  double walkTimeout = 600;  // s of robot time after which a walk still in process is a failure
  std::string scriptPath;   // for messages
  std::string scriptText;   // the interaction script, sent whole so that it runs between two ticks
  std::chrono::milliseconds connectTimeout{10000};
};

class DecisionMachine {
 public:
  DecisionMachine(MachineOptions options, Record& record);
  // Runs until INTERACTING or FAILED, or until a stop is requested.
  void run(std::stop_token stop);

 private:
  void runStates(std::stop_token stop);
  std::string command(const std::string& text);
  std::vector<double> readVector(const std::string& signal);
  double robotTime();
  bool waitWall(std::stop_token stop, std::chrono::milliseconds duration);

  MachineOptions options_;
  Record& record_;
  std::optional<client::CoshellClient> coshell_;
  double dt_ = 0;
};

}  // namespace sot::decision
