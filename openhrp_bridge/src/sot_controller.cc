#include <sot/coshell/coshell_server.hh>
#include <sot/coshell/orb_arguments.hh>
#include <sot/graph/access_policy.hh>
#include <sot/model/load_urdf.hh>
#include <sot/openhrp/sot_controller.hh>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

namespace sot::openhrp {

namespace {

std::string option(const simulator::RobotIo& io, const std::string& key, const std::string& fallback = "") {
  const auto& options = io.options();
  auto it = options.find(key);
  return it == options.end() ? fallback : it->second;
}

std::vector<std::string> splitPath(const std::string& path) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t slash = path.find('/', start);
    parts.push_back(path.substr(start, slash - start));
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return parts;
}

// Options allow-read, allow-write, allow-plugin-path: directories separated by ':'.
graph::AccessPolicy clientPolicy(const simulator::RobotIo& io) {
  graph::AccessPolicy policy = graph::AccessPolicy::clientDefaults(std::filesystem::current_path());
  const auto each = [&io](const std::string& key, auto allow) {
    const std::string list = option(io, key);
    std::size_t start = 0;
    while (start < list.size()) {
      const std::size_t colon = std::min(list.find(':', start), list.size());
      if (colon > start) allow(list.substr(start, colon - start));
      start = colon + 1;
    }
  };
  each("allow-read", [&](const std::string& directory) { policy.allowRead(directory); });
  each("allow-write", [&](const std::string& directory) { policy.allowWrite(directory); });
  each("allow-plugin-path", [&](const std::string& directory) { policy.allowPluginPath(directory); });
  return policy;
}

// About 3 hours of 5 ms periods: recording never reallocates in a run of any sensible length.
constexpr std::size_t kRecordedPeriods = 2'000'000;

}  // namespace

double PeriodTimes::percentile(double p) const {
  if (microseconds.empty()) return 0;
  std::vector<float> sorted = microseconds;
  const std::size_t k = std::min(sorted.size() - 1, static_cast<std::size_t>(p / 100.0 * double(sorted.size())));
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(k), sorted.end());
  return sorted[k];
}

std::size_t PeriodTimes::over(double limitMicroseconds) const {
  return static_cast<std::size_t>(
      std::count_if(microseconds.begin(), microseconds.end(), [&](float us) { return us > limitMicroseconds; }));
}

SotController::SotController(simulator::RobotIo& io) : io_(io) {
  times_.microseconds.reserve(kRecordedPeriods);
  times_.intervals.reserve(kRecordedPeriods);
}

SotController::~SotController() {
  if (loop_ || coshell_) stop();
}

void SotController::setModelName(const std::string& name) { modelName_ = name; }

void SotController::setTimeStep(double seconds) { engine_.setDt(seconds); }

void SotController::initialize() {
  const model::Model robot = model::loadUrdf(io_.modelPath());
  const std::vector<std::string>& joints = io_.jointNames();
  if (robot.jointNames != joints) {
    throw graph::GraphError("the simulated robot's joints differ from those of " + io_.modelPath());
  }
  const int n = static_cast<int>(joints.size());
  auto device = std::make_unique<Device>("OpenHRP");
  device->configure(n, robot.lowerPositionLimits, robot.upperPositionLimits, robot.velocityLimits);
  device->setJointNames(joints);
  device->setOdometryModel(robot, "RLEG_FORCE_SENSOR", "LLEG_FORCE_SENSOR");
  device_ = &static_cast<Device&>(engine_.pool().add(std::move(device), "OpenHRP"));
  engine_.pool().pin("OpenHRP", "the robot's control loop");
  references_.assign(joints.size(), 0.0);

  readSensors();
  const simulator::SensorState& s = io_.sensors();
  graph::Vector q(6 + n);
  for (int i = 0; i < 6; ++i) q[i] = s.basePose[i];
  for (int i = 0; i < n; ++i) q[6 + i] = s.jointPositions[i];
  device_->resetState(q);

  // The whole init script runs before the coshell is served: a client that finds sot/coshell in
  // the naming service finds the graph the script built, never half of it.
  const std::string script = option(io_, "script");
  if (!script.empty()) {
    const std::string printed = engine_.execute([&] { return interpreter_.runFile(script); });
    if (!printed.empty()) std::fputs(printed.c_str(), stdout);
  }
  engine_.setAccessPolicy(clientPolicy(io_));
  const std::string naming = option(io_, "naming");
  if (!naming.empty()) {
    const coshell::OrbArguments orb =
        coshell::splitOrbArguments({"sot-controller", "--naming", naming}, coshell::OrbRole::Server);
    coshell::CoshellServerOptions options;
    options.orbArguments = orb.orb;
    options.namingService = orb.namingService;
    const std::string coshellName = option(io_, "coshell", "sot/coshell");
    options.namePath = splitPath(coshellName);
    const std::string observerName = option(io_, "coshell-observer", coshellName + "-observer");
    options.observerNamePath = observerName == "none" ? std::vector<std::string>{} : splitPath(observerName);
    coshell_ = std::make_unique<coshell::CoshellServer>(engine_, interpreter_, options);
    coshell_->start();
  }
}

void SotController::start() { loop_.emplace(engine_); }

void SotController::readSensors() {
  const simulator::SensorState& s = io_.sensors();
  SensorReadings& r = device_->sensors();
  r.time = s.time;
  for (std::size_t i = 0; i < s.jointPositions.size(); ++i) {
    r.encoders[static_cast<Eigen::Index>(i)] = s.jointPositions[i];
    r.jointVelocities[static_cast<Eigen::Index>(i)] = s.jointVelocities[i];
  }
  for (std::size_t k = 0; k < 4; ++k) {
    for (int j = 0; j < 6; ++j) r.forces[k][j] = s.forceSensors[k][static_cast<std::size_t>(j)];
  }
  for (int j = 0; j < 3; ++j) {
    r.attitude[j] = s.attitude[static_cast<std::size_t>(j)];
    r.gyrometer[j] = s.rateGyro[static_cast<std::size_t>(j)];
    r.accelerometer[j] = s.accelerometer[static_cast<std::size_t>(j)];
  }
}

void SotController::input() {
  const auto now = std::chrono::steady_clock::now();
  interval_ = times_.microseconds.empty() ? 0.0F : std::chrono::duration<float, std::micro>(now - periodStart_).count();
  periodStart_ = now;
  readSensors();
}

void SotController::control() { engine_.tick(); }

void SotController::output() {
  const graph::Vector& q = device_->integratedState();
  for (std::size_t i = 0; i < references_.size(); ++i) references_[i] = q[6 + static_cast<Eigen::Index>(i)];
  io_.setJointReferences(references_);
  const auto elapsed = std::chrono::steady_clock::now() - periodStart_;
  if (times_.microseconds.size() < times_.microseconds.capacity()) {
    times_.microseconds.push_back(std::chrono::duration<float, std::micro>(elapsed).count());
    times_.intervals.push_back(interval_);
  }
}

void SotController::stop() {
  // Released first: from now on a posted job runs at once, so the calls the coshell waits for
  // finish although no tick will come.
  loop_.reset();
  if (coshell_) {
    // From a thread of its own: in sot-controller, stop() is a CORBA upcall, and a POA of the
    // same ORB cannot wait there for its calls in progress (BAD_INV_ORDER_WouldDeadLock).
    std::thread([this] { coshell_->stop(); }).join();
    coshell_.reset();
  }
  if (!times_.microseconds.empty()) {
    const double periodUs = engine_.dt() * 1e6;
    std::fprintf(stderr,
                 "sot-controller: %zu periods, input+control+output p50 %.1f us, p99 %.1f us, max %.1f us, "
                 "%zu over the %.0f us period; %s",
                 times_.microseconds.size(), times_.percentile(50), times_.percentile(99), times_.percentile(100),
                 times_.over(periodUs), periodUs, device_ ? device_->statusText().c_str() : "\n");
    const std::string timing = option(io_, "timing");
    if (!timing.empty()) {
      std::ofstream out(timing);
      for (std::size_t i = 0; i < times_.microseconds.size(); ++i)
        out << times_.microseconds[i] << ' ' << times_.intervals[i] << '\n';
    }
  }
}

}  // namespace sot::openhrp
