// sot-server: a Stack of Tasks engine with no robot, ticking every dt and served over CORBA.
#include <sot/coshell/coshell_server.hh>
#include <sot/coshell/naming.hh>
#include <sot/coshell/orb.hh>
#include <sot/coshell/orb_arguments.hh>
#include <sot/coshell/server_command_line.hh>
#include <sot/coshell/shutdown_signals.hh>
#include <sot/coshell/tick_loop.hh>

#include <sot/graph/access_policy.hh>

#include <boost/program_options.hpp>

#include <csignal>
#include <filesystem>
#include <iostream>

namespace po = boost::program_options;

namespace {

constexpr const char* kUsageText = R"(Usage: sot-server [OPTIONS]

Runs a Stack of Tasks engine without a robot: loads the plugins, runs the script, then ticks
every dt seconds and serves the coshell (SOT_Server_Command) registered in the naming service.
Clients: coshell -c "pool.list". SIGINT or SIGTERM unregisters the name and exits with 0.

Clients are bound by an access policy ('coshell -c coshell.policy' shows it): their commands
read files only under the working directory (and --allow-read DIR), write only under its out/
(and --allow-write DIR), never a FIFO or a device, and load plugins by name (a path only from
--allow-plugin-path DIR). The scripts of the command line are not bound by it. NAME serves
operators; NAME-observer (--observer-name) serves observers, who read and change nothing.

Options:
)";

}  // namespace

int main(int argc, char** argv) {
  sot::coshell::ShutdownSignals shutdownSignals;
  sot::coshell::OrbArguments args;
  std::string name;
  std::vector<std::string> plugins;
  std::vector<std::string> scripts;
  std::vector<std::string> readDirectories, writeDirectories, pluginDirectories;
  std::string observerName;
  std::string operatorSocket;
  double dt = 0.005;
  int realtimePriority = 20;
  po::options_description options;
  options.add_options()("help,h", "print this help")(
      "naming", po::value<std::string>(),
      "HOST:PORT of the naming service (-ORBInitRef NameService=corbaname::HOST:PORT)")(
      "name", po::value(&name)->default_value("sot/coshell"),
      "where to register in the naming service (CONTEXT/.../OBJECT)")(
      "observer-name", po::value(&observerName),
      "where to register the observer coshell (default: NAME-observer; 'none': no observer coshell)")(
      "operator-socket", po::value(&operatorSocket),
      "serve operators only through the Unix socket PATH (mode 0600: only this account may command; "
      "observers stay on TCP)")("allow-read", po::value(&readDirectories)->composing(),
                                "let clients read files under DIR, beside the working directory (repeatable)")(
      "allow-write", po::value(&writeDirectories)->composing(),
      "let clients write files under DIR, beside the working directory's out/ (repeatable)")(
      "allow-plugin-path", po::value(&pluginDirectories)->composing(),
      "let clients load plugins by path from DIR (repeatable; by name is always allowed)")(
      "plugin", po::value(&plugins)->composing(), "load the plugin NAME at start (repeatable)")(
      "script", po::value(&scripts)->composing(), "run the script FILE at start, after the plugins (repeatable)")(
      "dt", po::value(&dt)->default_value(0.005), "control period in seconds")(
      "realtime-priority", po::value(&realtimePriority)->default_value(20),
      "SCHED_FIFO priority of the tick loop (0: ordinary scheduling; ignored when not permitted)");
  po::variables_map vm;
  try {
    args = sot::coshell::parseServerCommandLine(argc, argv, options, vm);
  } catch (const std::exception& error) {
    std::cerr << "sot-server: " << error.what() << "\n(sot-server --help for usage)" << std::endl;
    return 2;
  }
  if (vm.count("help")) {
    std::cout << kUsageText << options << sot::coshell::orbOptionsHelp(sot::coshell::OrbRole::Server);
    return 0;
  }
  if (!operatorSocket.empty()) {
    try {
      sot::coshell::addOperatorSocket(args, operatorSocket);
    } catch (const std::exception& error) {
      std::cerr << "sot-server: " << error.what() << std::endl;
      return 1;
    }
  }

  sot::graph::Engine engine;
  sot::script::Interpreter interpreter(engine);
  std::vector<std::string> namePath, observerNamePath;
  try {
    namePath = sot::coshell::parseNamePath(name);
    if (observerName != "none") {
      observerNamePath = sot::coshell::parseNamePath(observerName.empty() ? name + "-observer" : observerName);
    }
    sot::graph::AccessPolicy policy = sot::graph::AccessPolicy::clientDefaults(std::filesystem::current_path());
    for (const std::string& directory : readDirectories) policy.allowRead(directory);
    for (const std::string& directory : writeDirectories) policy.allowWrite(directory);
    for (const std::string& directory : pluginDirectories) policy.allowPluginPath(directory);
    engine.setAccessPolicy(std::move(policy));
    engine.setDt(dt);
    for (const std::string& plugin : plugins) interpreter.runText("loadPlugin " + plugin, "--plugin");
    for (const std::string& script : scripts) std::cout << interpreter.runFile(script) << std::flush;
  } catch (const std::exception& error) {
    std::cerr << "sot-server: " << error.what() << std::endl;
    return 1;
  }

  sot::coshell::TickLoop loop(engine, realtimePriority);
  loop.start();
  sot::coshell::CoshellServer coshell(engine, interpreter,
                                      {.orbArguments = args.orb,
                                       .namingService = args.namingService,
                                       .namePath = namePath,
                                       .observerNamePath = observerNamePath,
                                       .operatorSocket = operatorSocket,
                                       .wake = [&loop] { loop.wake(); }});
  try {
    coshell.start();
  } catch (const std::exception& error) {
    std::cerr << "sot-server: " << error.what() << std::endl;
    return 1;
  }
  std::cout << "sot-server: serving " << name
            << (observerNamePath.empty() ? "" : " (observers: " + sot::coshell::formatNamePath(observerNamePath) + ")")
            << " in the naming service at " << args.namingService << ", dt " << engine.dt() << " s" << std::endl;

  const int received = shutdownSignals.wait();
  std::cout << "sot-server: " << (received == SIGINT ? "SIGINT" : "SIGTERM") << ", shutting down" << std::endl;
  // The loop first: the jobs still queued run as it lets go of the engine, while the servant
  // that posted them is alive; the calls still in progress then run at once, and stop() waits
  // for them before it releases the servant.
  loop.stop();
  coshell.stop();
  sot::coshell::initOrb(args.orb)->destroy();
  return 0;
}
