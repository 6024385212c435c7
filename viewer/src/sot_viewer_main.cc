// sot-viewer: the robot in the browser, live or from a recording.
#include <sot/viewer/live_source.hh>
#include <sot/viewer/replay_source.hh>
#include <sot/viewer/web_server.hh>

#include <sot/coshell/orb.hh>
#include <sot/coshell/orb_arguments.hh>
#include <sot/coshell/shutdown_signals.hh>

#include <boost/program_options.hpp>

#include <csignal>
#include <iostream>
#include <memory>
#include <thread>

namespace po = boost::program_options;

namespace {

constexpr const char* kUsage =
    "sot-viewer: HRP-2 in the browser. Live, it observes the running system through the naming\n"
    "service (the simulated robot, the watched signals, the stack, the graph, the decision state) and\n"
    "never commands anything; with --replay it plays a recorded run.\n"
    "  sot-viewer --naming HOST:PORT [--listen 127.0.0.1:8080]\n"
    "  sot-viewer --replay out/trace.csv [--signals out/signals.csv]\n"
    "Then open the URL it prints.\n\n";

}  // namespace

int main(int argc, char** argv) {
  sot::coshell::ShutdownSignals shutdownSignals;
  sot::viewer::LiveOptions live;
  sot::viewer::ReplayOptions replay;
  std::string listen;
  sot::viewer::WebRoots roots;
  std::vector<std::string> signals;
  po::options_description options;
  options.add_options()("help,h", "print this help")(
      "naming", po::value<std::string>(),
      "HOST:PORT of the naming service the system is registered in (default: omniORB's configuration)")(
      "listen", po::value(&listen)->default_value("127.0.0.1:8080"), "ADDRESS:PORT of the page (port 0: any free one)")(
      "rate", po::value(&live.rate)->default_value(50), "frames per second sent to the pages (1 to 200)")(
      "signal", po::value(&signals)->composing(),
      "a vector signal watched from the start (repeatable; default dyn.com, pg.zmpref, pg.footprints)")(
      "simulator", po::value(&live.simulatorName)->default_value(live.simulatorName),
      "the DynamicsSimulator's name in the naming service")(
      "coshell", po::value(&live.coshellName)->default_value(live.coshellName), "the coshell's name")(
      "decision", po::value(&live.decisionName)->default_value(live.decisionName), "the decision server's name")(
      "replay", po::value(&replay.trace), "a sot-simulator --log to play back instead (no system needed)")(
      "signals", po::value(&replay.signals), "with --replay: the tracer's CSV of the same run")(
      "web-root", po::value<std::string>()->default_value(SOT_VIEWER_WEB_ROOT), "the page's folder")(
      "vendor-root", po::value<std::string>()->default_value(SOT_VIEWER_VENDOR_ROOT),
      "the npm packages' folder (node_modules, from scripts/setup)")(
      "model-root", po::value<std::string>()->default_value(SOT_VIEWER_MODEL_ROOT), "the robot's URDF folder");
  po::variables_map vm;
  sot::coshell::OrbArguments args;
  try {
    std::vector<std::string> all(argv, argv + argc);
    // A call to a peer that stopped answering gives up after 2 s instead of waiting for ever.
    all.insert(all.begin() + 1, {"--call-timeout", "2"});
    args = sot::coshell::splitOrbArguments(all, sot::coshell::OrbRole::Client);
    po::store(po::command_line_parser(std::vector<std::string>(args.program.begin() + 1, args.program.end()))
                  .options(options)
                  .run(),
              vm);
    po::notify(vm);
    if (vm.count("help")) {
      std::cout << kUsage << options << sot::coshell::orbOptionsHelp(sot::coshell::OrbRole::Client);
      return 0;
    }
    if (!(live.rate >= 1 && live.rate <= 200)) throw std::invalid_argument("--rate: from 1 to 200 frames per second");
    replay.rate = live.rate;
    if (vm.count("signals") && !vm.count("replay")) throw std::invalid_argument("--signals goes with --replay");
    if (!signals.empty()) live.signals = signals;
    roots = {vm["web-root"].as<std::string>(), vm["vendor-root"].as<std::string>(), vm["model-root"].as<std::string>()};
    if (!std::filesystem::is_regular_file(roots.web / "index.html"))
      throw std::invalid_argument("no index.html in --web-root " + roots.web.string());
    if (!std::filesystem::is_directory(roots.vendor / "three"))
      throw std::invalid_argument("no three.js in --vendor-root " + roots.vendor.string() +
                                  " (scripts/setup installs it with npm ci)");
    live.orbArguments = args.orb;
    live.namingService = args.namingService;
  } catch (const std::exception& error) {
    std::cerr << "sot-viewer: " << error.what() << "\n(sot-viewer --help for usage)" << std::endl;
    return 2;
  }

  std::unique_ptr<sot::viewer::Source> source;
  std::unique_ptr<sot::viewer::WebServer> server;
  try {
    if (vm.count("replay"))
      source = std::make_unique<sot::viewer::ReplaySource>(replay);
    else
      source = std::make_unique<sot::viewer::LiveSource>(live);
    server = std::make_unique<sot::viewer::WebServer>(
        listen, roots,
        [&source](const sot::viewer::ClientMessage& message, const sot::viewer::WebServer::Reply& reply) {
          source->handle(message, reply);
        });
  } catch (const std::exception& error) {
    std::cerr << "sot-viewer: " << error.what() << std::endl;
    return 1;
  }
  std::cout << "sot-viewer: " << (vm.count("replay") ? "replaying " + replay.trace : "observing " + args.namingService)
            << "; open " << server->url() << std::endl;
  std::jthread sampler([&](const std::stop_token& stop) { source->run(stop, *server); });

  const int received = shutdownSignals.wait();
  std::cout << "sot-viewer: " << (received == SIGINT ? "SIGINT" : "SIGTERM") << ", shutting down" << std::endl;
  sampler.request_stop();
  sampler.join();
  server.reset();
  source.reset();
  if (!vm.count("replay")) sot::coshell::initOrb(args.orb)->destroy();
  return 0;
}
