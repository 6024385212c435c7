// sot-simulator: HRP-2 in Bullet driven by an OpenHRP-style controller every 5 ms.
#include <boost/program_options.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <thread>

#include <sot/simulator/control_loop.hh>
#include <sot/simulator/controller_library.hh>
#include <sot/simulator/corba/simulator_server.hh>
#include <sot/simulator/csv_log.hh>
#include <sot/simulator/simulated_robot_io.hh>
#include <sot/simulator/simulation.hh>

namespace {

namespace po = boost::program_options;
using namespace sot::simulator;
using Clock = std::chrono::steady_clock;

// Exit statuses besides 0 (docs/simulator.md).
constexpr int kExitError = 1;
constexpr int kExitUsage = 2;
constexpr int kExitPhysicsDiverged = 3;

std::atomic<bool> stopRequested{false};

void requestStop(int) { stopRequested = true; }

std::map<std::string, std::string> parseControllerOptions(const std::vector<std::string>& pairs) {
  std::map<std::string, std::string> options;
  for (const std::string& pair : pairs) {
    const auto equals = pair.find('=');
    if (equals == std::string::npos || equals == 0) {
      throw po::error("--controller-option expects KEY=VALUE, got '" + pair + "'");
    }
    options[pair.substr(0, equals)] = pair.substr(equals + 1);
  }
  return options;
}

int run(const po::variables_map& arguments) {
  Scene scene = loadScene(arguments["scene"].as<std::string>());
  if (arguments.count("solver")) {
    scene.solver = arguments["solver"].as<std::string>() == "pgs" ? Scene::Solver::kPgs : Scene::Solver::kLcp;
  }
  if (arguments.count("solver-iterations")) scene.solverIterations = arguments["solver-iterations"].as<int>();
  Simulation simulation(scene);
  std::mutex simulationMutex;

  std::unique_ptr<corba::SimulatorServer> server;
  if (arguments.count("naming")) {
    server =
        std::make_unique<corba::SimulatorServer>(simulation, simulationMutex, arguments["naming"].as<std::string>(),
                                                 corba::endpointsOf(arguments["listen"].as<std::vector<std::string>>(),
                                                                    arguments["endpoint"].as<std::string>()));
  }
  std::unique_ptr<SimulatedRobotIo> robotIo;
  std::unique_ptr<ControllerLibrary> library;
  std::unique_ptr<Controller> controller;
  if (arguments.count("controller")) {
    robotIo = std::make_unique<SimulatedRobotIo>(
        simulation, parseControllerOptions(arguments["controller-option"].as<std::vector<std::string>>()));
    library = std::make_unique<ControllerLibrary>(arguments["controller"].as<std::string>());
    controller = library->create(*robotIo);
  } else if (arguments.count("remote-controller")) {
    controller = server->remoteController(arguments["remote-controller"].as<std::string>());
  }
  std::optional<CsvLog> log;
  if (arguments.count("log")) {
    std::vector<std::string> personFrames;
    for (const ScenePerson& person : scene.persons) personFrames.push_back(person.frame);
    log.emplace(arguments["log"].as<std::string>(), simulation.jointNames(), personFrames);
  }

  std::signal(SIGINT, requestStop);
  std::signal(SIGTERM, requestStop);
  const double duration = arguments["duration"].as<double>();
  const bool realtime = arguments.count("realtime") > 0;
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(Simulation::kControlPeriod));
  std::int64_t overruns = 0;
  int status = 0;

  ControlLoop loop(simulation, simulationMutex, controller.get(), robotIo.get());
  const Clock::time_point wallStart = Clock::now();
  try {
    loop.start();
    std::vector<Simulation::PersonReading> persons;
    const auto writeLog = [&] {
      simulation.persons(persons);
      log->write(simulation.sensors(), simulation.contactSolve(), persons);
    };
    if (log) writeLog();
    Clock::time_point deadline = wallStart;
    std::vector<std::string> awaitedPersons;
    for (const ScenePerson& person : scene.persons) awaitedPersons.push_back(person.frame);
    while (!stopRequested && simulation.time() < duration - 1e-9) {
      loop.runPeriod();
      if (log) writeLog();
      std::erase_if(awaitedPersons, [&](const std::string& frame) {
        const std::optional<double> since = simulation.personHoldStart(frame);
        if (since) {
          std::printf("sot-simulator: t=%.3f s: the person takes hold of %s\n", *since, frame.c_str());
          std::fflush(stdout);  // a log file is read while the run goes on (scripts/demo)
        }
        return since.has_value();
      });
      if (realtime) {
        deadline += period;
        const Clock::time_point now = Clock::now();
        if (now > deadline + period) {
          if (overruns++ == 0) {
            std::cerr << "sot-simulator: t=" << simulation.time() << " s: control period overran by "
                      << std::chrono::duration<double, std::milli>(now - deadline).count() << " ms\n";
          }
          deadline = now;
        } else {
          std::this_thread::sleep_until(deadline);
        }
      }
    }
    loop.stop();
  } catch (const PhysicsDiverged& diverged) {
    // The log ends with the last sound period; the controller is stopped as at the end of a run.
    std::cerr << "sot-simulator: " << diverged.what() << "; stopping\n";
    status = kExitPhysicsDiverged;
    loop.stop();
  } catch (const std::exception& error) {
    std::cerr << "sot-simulator: " << error.what() << "\n";
    status = kExitError;
  }
  const double wall = std::chrono::duration<double>(Clock::now() - wallStart).count();
  std::string contacts;
  if (const ResidualHistogram& residuals = simulation.contactSolveResiduals(); residuals.count() > 0) {
    char line[160];
    std::snprintf(line, sizeof line, "; contact solve residual median %.1e, p99 %.1e m/s, %zu of %zu steps unsettled",
                  residuals.quantile(0.5), residuals.quantile(0.99), simulation.unconvergedContactSolves(),
                  residuals.count());
    contacts = line;
  }
  std::printf("sot-simulator: simulated %.3f s in %.3f s wall (%.2fx real time)%s; %s%s%s\n", simulation.time(), wall,
              wall > 0.0 ? simulation.time() / wall : 0.0, stopRequested ? ", stopped by signal" : "",
              simulation.referenceGuard().summary().c_str(),
              realtime ? ("; " + std::to_string(overruns) + " overruns").c_str() : "", contacts.c_str());
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description description(
      "sot-simulator: HRP-2 in Bullet (1 ms physics) driven every 5 ms by an OpenHRP-style controller\n"
      "Exit status: 0; 1 on an error; 2 on a bad command line; 3 when the physics diverged (the\n"
      "simulation stops at the first non-finite or absurdly fast base or joint)\n"
      "Options");
  description.add_options()("help,h", "print this help")(
      "scene", po::value<std::string>()->default_value(SOT_SIMULATOR_DEFAULT_SCENE), "scene file")(
      "controller", po::value<std::string>(), "controller plugin (shared library) to load")(
      "controller-option", po::value<std::vector<std::string>>()->default_value({}, "")->composing(),
      "KEY=VALUE handed to the controller (repeatable)")(
      "duration", po::value<double>()->default_value(std::numeric_limits<double>::infinity(), "until stopped"),
      "simulated seconds to run")("realtime", "pace control periods at wall time and report overruns")(
      "log", po::value<std::string>(), "write a CSV log of the waist, joints and force sensors")(
      "naming", po::value<std::string>(), "HOST:PORT of the CORBA naming service; serves the DynamicsSimulator")(
      "endpoint", po::value<std::string>()->default_value("giop:tcp:127.0.0.1:"),
      "CORBA endpoint to listen on (loopback by default)")(
      "listen", po::value<std::vector<std::string>>()->default_value({}, "")->composing(),
      "ADDRESS[:PORT] to serve on instead of --endpoint (repeatable); the published references carry ADDRESS")(
      "remote-controller", po::value<std::string>(),
      "name of a remote OpenHRP::Controller in the naming service (needs --naming)")(
      "solver", po::value<std::string>(),
      "lcp or pgs: override the scene's contact solve (lcp converges every step; pgs is Bullet's projected "
      "Gauss-Seidel)")("solver-iterations", po::value<int>(), "override the scene's pgs iteration count");
  po::variables_map arguments;
  try {
    po::store(po::parse_command_line(argc, argv, description), arguments);
    po::notify(arguments);
    if (arguments.count("help")) {
      std::cout << description << "\n";
      return 0;
    }
    if (arguments.count("controller") && arguments.count("remote-controller")) {
      throw po::error("--controller and --remote-controller exclude each other");
    }
    if (arguments.count("remote-controller") && !arguments.count("naming")) {
      throw po::error("--remote-controller needs --naming HOST:PORT");
    }
    parseControllerOptions(arguments["controller-option"].as<std::vector<std::string>>());
    if (arguments.count("solver") && arguments["solver"].as<std::string>() != "lcp" &&
        arguments["solver"].as<std::string>() != "pgs") {
      throw po::error("--solver expects lcp or pgs, got '" + arguments["solver"].as<std::string>() + "'");
    }
    if (arguments.count("solver-iterations") && arguments["solver-iterations"].as<int>() < 1) {
      throw po::error("--solver-iterations must be at least 1");
    }
  } catch (const po::error& error) {
    std::cerr << "sot-simulator: " << error.what() << "\n" << description << "\n";
    return kExitUsage;
  }
  try {
    return run(arguments);
  } catch (const std::exception& error) {
    std::cerr << "sot-simulator: " << error.what() << "\n";
    return kExitError;
  }
}
