// sot-decision: the decision server of the case study (paper §IV-B), serving Decision.idl.
#include "decision_servant.hh"

#include <sot/decision/decision_machine.hh>

#include <sot/coshell/naming.hh>
#include <sot/coshell/orb.hh>
#include <sot/coshell/orb_arguments.hh>
#include <sot/coshell/server_command_line.hh>
#include <sot/coshell/served_object.hh>
#include <sot/coshell/shutdown_signals.hh>

#include <boost/program_options.hpp>

#include <charconv>
#include <cmath>
#include <csignal>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>
#include <unistd.h>

namespace po = boost::program_options;

namespace {

constexpr const char* kUsageText = R"(Usage: sot-decision --person X,Y,YAW | --person-signal E.SIG [OPTIONS]

The decision server of the case study. It finds the coshell and the planner in the naming
service, asks the planner for the footsteps that bring the robot DISTANCE m in front of the
person, facing them, and sends them with `pg.parsecmd :stepseq …`. Every poll period of robot
time (the engine's clock) it reads pg.inprocess; once that is 0 it runs the interaction script
through the coshell (e.g. remove taskLegs, push taskForce and taskForceLH). A failure (a command
the coshell refuses, the planner's refusal, a server gone) stops it in the FAILED state with
what failed. With --together, INTERACTING then watches the pull on the hands: past
--together-pull for --together-time, the person is leading; it runs the walking-together
scripts (JOINING), follows the walk (WALKING_TOGETHER) and, once it is over, turns on-line
walking off: STANDING. Its state and transitions are served as Decision::DecisionServer. SIGINT
or SIGTERM unregisters the name and exits with 0.

Options:
)";

sot::decision::PersonPose parsePerson(const std::string& text) {
  double values[3];
  const char* at = text.data();
  const char* end = text.data() + text.size();
  for (int i = 0; i < 3; ++i) {
    const auto [next, error] = std::from_chars(at, end, values[i]);
    const bool separated = i == 2 ? next == end : next != end && *next == ',';
    if (error != std::errc() || !separated || !std::isfinite(values[i])) {
      throw std::invalid_argument("--person expects X,Y,YAW (m, m, degrees), got '" + text + "'");
    }
    at = next + 1;
  }
  return {values[0], values[1], values[2]};
}

sot::decision::FirstFoot parseFoot(const std::string& text) {
  if (text == "auto") return sot::decision::FirstFoot::Auto;
  if (text == "right") return sot::decision::FirstFoot::Right;
  if (text == "left") return sot::decision::FirstFoot::Left;
  throw std::invalid_argument("--first-foot expects auto, right or left, got '" + text + "'");
}

std::string readFile(const std::string& path, const char* what) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(std::string("cannot read the ") + what + " script '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

int main(int argc, char** argv) {
  sot::coshell::ShutdownSignals shutdownSignals;
  sot::coshell::OrbArguments args;
  sot::decision::MachineOptions machine;
  std::string name, coshellName, plannerName, person, firstFoot;
  std::vector<std::string> pullSignals;
  double connectTimeout = 10, reconnectTimeout = 60;
  po::options_description options;
  options.add_options()("help,h", "print this help")(
      "naming", po::value<std::string>(),
      "HOST:PORT of the naming service (-ORBInitRef NameService=corbaname::HOST:PORT)")(
      "name", po::value(&name)->default_value("sot/decision"),
      "where to register in the naming service (CONTEXT/.../OBJECT)")(
      "coshell", po::value(&coshellName)->default_value("sot/coshell"), "the coshell's name in the naming service")(
      "planner", po::value(&plannerName)->default_value("sot/planner"), "the planner's name in the naming service")(
      "person", po::value(&person), "X,Y,YAW: where the person stands (m, world) and the way they face (degrees)")(
      "person-signal", po::value(&machine.personSignal),
      "or a vector signal read with readVector: the person's [x y yaw] (m, m, rad)")(
      "distance", po::value(&machine.distance)->default_value(0.5),
      "m, from the person to the robot's waist at the end")(
      "robot-state", po::value(&machine.robotStateSignal)->default_value("pg.position"),
      "the robot state signal [x y z roll pitch yaw …] the walk starts from")(
      "first-foot", po::value(&firstFoot)->default_value("auto"), "auto, right or left: the foot that steps first")(
      "pg", po::value(&machine.patternGenerator)->default_value("pg"), "the pattern generator entity")(
      "poll-period", po::value(&machine.pollPeriod)->default_value(1.0),
      "s of robot time between two readings of pg.inprocess")(
      "walk-timeout", po::value(&machine.walkTimeout)->default_value(600),
      "s of robot time: a walk still in process after that is a failure")(
      "interaction-script", po::value(&machine.scriptPath)->default_value("scripts/interact.sot"),
      "the script run through the coshell once the walk is over (read here, sent whole)")(
      "together", po::value(&machine.togetherPaths)->composing(),
      "walk together when the person leads: the script (repeat for several, run in order) that INTERACTING runs "
      "once the pull stays past --together-pull for --together-time (e.g. scripts/walk-with-person.sot, then "
      "scripts/led-by-hand.sot)")("together-pull", po::value(&machine.pullThreshold)->default_value(15),
                                  "N: the horizontal pull on a hand that means the person leads")(
      "together-time", po::value(&machine.pullTime)->default_value(0.5), "s of robot time the pull must last")(
      "pull-signal", po::value(&pullSignals)->composing(),
      "a wrench [f; τ] whose horizontal force is a pull (repeat for several; default taskForce.error and "
      "taskForceLH.error)")("connect-timeout", po::value(&connectTimeout)->default_value(10),
                            "s to wait for the coshell and the planner")(
      "reconnect-timeout", po::value(&reconnectTimeout)->default_value(60),
      "s the coshell may stay unreachable (a cut link, a restart) before the machine fails")(
      "exit-when-finished", "exit once INTERACTING (with --together: STANDING) (status 0) or FAILED (status 1)");
  po::variables_map vm;
  try {
    args = sot::coshell::parseServerCommandLine(argc, argv, options, vm);
    if (vm.count("help")) {
      std::cout << kUsageText << options << sot::coshell::orbOptionsHelp(sot::coshell::OrbRole::Server);
      return 0;
    }
    if (vm.count("person") == vm.count("person-signal"))
      throw std::invalid_argument("give either --person or --person-signal");
    if (vm.count("person")) machine.person = parsePerson(person);
    machine.firstFoot = parseFoot(firstFoot);
    if (!(machine.pollPeriod > 0)) throw std::invalid_argument("--poll-period must be positive");
    if (!(machine.walkTimeout > 0)) throw std::invalid_argument("--walk-timeout must be positive");
    if (!(connectTimeout >= 0)) throw std::invalid_argument("--connect-timeout must be at least 0");
    machine.connectTimeout = std::chrono::milliseconds(static_cast<long>(connectTimeout * 1000));
    if (!(reconnectTimeout >= 0)) throw std::invalid_argument("--reconnect-timeout must be at least 0");
    machine.reconnectTimeout = std::chrono::milliseconds(static_cast<long>(reconnectTimeout * 1000));
    machine.scriptText = readFile(machine.scriptPath, "interaction");
    for (const std::string& path : machine.togetherPaths)
      machine.togetherText += readFile(path, "walking-together") + "\n";
    if (!(machine.pullThreshold > 0)) throw std::invalid_argument("--together-pull must be positive");
    if (!(machine.pullTime >= 0)) throw std::invalid_argument("--together-time must be at least 0");
    if (!pullSignals.empty()) machine.pullSignals = pullSignals;
    machine.coshell = {.orbArguments = args.orb,
                       .namingService = args.namingService,
                       .namePath = sot::coshell::parseNamePath(coshellName),
                       .ior = {},
                       .reconnectTimeout = machine.connectTimeout};
    machine.orbArguments = args.orb;
    machine.namingService = args.namingService;
    machine.plannerPath = sot::coshell::parseNamePath(plannerName);
  } catch (const std::exception& error) {
    std::cerr << "sot-decision: " << error.what() << "\n(sot-decision --help for usage)" << std::endl;
    return 2;
  }

  sot::decision::Record record;
  CORBA::ORB_var orb;
  std::unique_ptr<sot::coshell::ServedObject> served;
  try {
    orb = sot::coshell::initOrb(args.orb);
    served = std::make_unique<sot::coshell::ServedObject>(orb, new sot::decision::DecisionServant(record),
                                                          sot::coshell::parseNamePath(name), args.namingService);
  } catch (const std::exception& error) {
    std::cerr << "sot-decision: " << error.what() << std::endl;
    return 1;
  }
  std::cout << "sot-decision: serving " << name << " in the naming service at " << args.namingService << std::endl;

  const bool exitWhenFinished = vm.count("exit-when-finished") > 0;
  std::jthread decision([&](const std::stop_token& stop) {
    sot::decision::DecisionMachine(machine, record).run(stop);
    // The signal wakes main's wait; it is the process's, not this thread's (which blocks it).
    if (exitWhenFinished && !stop.stop_requested()) kill(getpid(), SIGTERM);
  });

  const int received = shutdownSignals.wait();
  std::cout << "sot-decision: " << (received == SIGINT ? "SIGINT" : "SIGTERM") << ", shutting down" << std::endl;
  decision.request_stop();
  decision.join();
  served.reset();
  orb->destroy();
  return exitWhenFinished && record.snapshot().state == sot::decision::StateId::Failed ? 1 : 0;
}
