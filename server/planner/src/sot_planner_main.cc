// sot-planner: the footstep planner of the case study, served over CORBA (PathPlanner.idl).
#include "planner_servant.hh"

#include <sot/coshell/naming.hh>
#include <sot/coshell/orb.hh>
#include <sot/coshell/orb_arguments.hh>
#include <sot/coshell/server_command_line.hh>
#include <sot/coshell/served_object.hh>
#include <sot/coshell/shutdown_signals.hh>

#include <boost/program_options.hpp>

#include <csignal>
#include <iostream>
#include <sstream>

namespace po = boost::program_options;

namespace {

constexpr const char* kUsageText = R"(Usage: sot-planner [OPTIONS]

Plans HRP-2's footsteps from where it stands to a goal (or to stand in front of a person, facing
them), as the triples of the pattern generator's `pg.parsecmd :stepseq dx dy dθ …`, and serves
them over CORBA (PathPlanner::Planner) registered in the naming service. The limits default to
the pattern generator's. SIGINT or SIGTERM unregisters the name and exits with 0.

Options:
)";

// A default as the user would type it (0.3, not 0.29999999999999999).
std::string shown(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

}  // namespace

int main(int argc, char** argv) {
  sot::coshell::ShutdownSignals shutdownSignals;
  sot::coshell::OrbArguments args;
  std::string name;
  sot::planner::PlannerParameters parameters;
  po::options_description options;
  options.add_options()("help,h", "print this help")(
      "naming", po::value<std::string>(),
      "HOST:PORT of the naming service (-ORBInitRef NameService=corbaname::HOST:PORT)")(
      "name", po::value(&name)->default_value("sot/planner"),
      "where to register in the naming service (CONTEXT/.../OBJECT)")(
      "max-stride", po::value(&parameters.maxStride)->default_value(parameters.maxStride, shown(parameters.maxStride)),
      "m, swing ankle from its place beside the support ankle")(
      "max-turn",
      po::value(&parameters.maxTurnDegrees)->default_value(parameters.maxTurnDegrees, shown(parameters.maxTurnDegrees)),
      "degrees per step")(
      "min-lateral-gap",
      po::value(&parameters.minLateralGap)->default_value(parameters.minLateralGap, shown(parameters.minLateralGap)),
      "m, ankles across the support foot's axis (less: the feet cross)")(
      "feet-width", po::value(&parameters.feetWidth)->default_value(parameters.feetWidth, shown(parameters.feetWidth)),
      "m, ankle to ankle, standing")(
      "ankle-forward",
      po::value(&parameters.ankleForward)->default_value(parameters.ankleForward, shown(parameters.ankleForward)),
      "m, ankles ahead of the waist's ground projection, standing")(
      "max-steps", po::value(&parameters.maxSteps)->default_value(parameters.maxSteps), "triples of a plan at most");
  po::variables_map vm;
  std::vector<std::string> namePath;
  try {
    args = sot::coshell::parseServerCommandLine(argc, argv, options, vm);
    namePath = sot::coshell::parseNamePath(name);
    sot::planner::checkParameters(parameters);
  } catch (const std::exception& error) {
    std::cerr << "sot-planner: " << error.what() << "\n(sot-planner --help for usage)" << std::endl;
    return 2;
  }
  if (vm.count("help")) {
    std::cout << kUsageText << options << sot::coshell::orbOptionsHelp(sot::coshell::OrbRole::Server);
    return 0;
  }

  CORBA::ORB_var orb;
  std::unique_ptr<sot::coshell::ServedObject> served;
  try {
    orb = sot::coshell::initOrb(args.orb);
    served = std::make_unique<sot::coshell::ServedObject>(orb, new sot::planner::PlannerServant(parameters), namePath,
                                                          args.namingService);
  } catch (const std::exception& error) {
    std::cerr << "sot-planner: " << error.what() << std::endl;
    return 1;
  }
  std::cout << "sot-planner: serving " << name << " in the naming service at " << args.namingService << std::endl;

  const int received = shutdownSignals.wait();
  std::cout << "sot-planner: " << (received == SIGINT ? "SIGINT" : "SIGTERM") << ", shutting down" << std::endl;
  served.reset();
  orb->destroy();
  return 0;
}
