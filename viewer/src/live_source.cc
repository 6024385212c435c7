#include <sot/viewer/frame.hh>
#include <sot/viewer/graph_drawing.hh>
#include <sot/viewer/live_source.hh>

#include <sot/client/coshell_client.hh>
#include <sot/coshell/naming.hh>
#include <sot/coshell/orb.hh>

#include "Decision.hh"
#include "OpenHRP.hh"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <iostream>
#include <mutex>
#include <thread>
#include <utility>

namespace sot::viewer {

namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kRetryPeriod = std::chrono::seconds(1);
constexpr auto kSlowReadPeriod = std::chrono::seconds(1);

double wallClockMs() {
  return std::chrono::duration<double, std::milli>(std::chrono::system_clock::now().time_since_epoch()).count();
}

struct Connection {
  bool connected = false;
  std::string message = "not yet reached";
  bool operator==(const Connection&) const = default;
};

std::string connectionJson(const Connection& connection) {
  return "{\"connected\":" + std::string(connection.connected ? "true" : "false") +
         ",\"message\":" + jsonString(connection.message) + "}";
}

}  // namespace

struct LiveSource::Impl {
  explicit Impl(LiveOptions given) : options(std::move(given)) {}

  LiveOptions options;
  std::vector<std::string> simulatorPath, coshellPath, decisionPath;  // parsed once: a bad one is a usage error
  std::mutex requestsMutex;
  std::vector<std::pair<ClientMessage, WebServer::Reply>> requests;

  // The sampling thread only:
  CORBA::ORB_var orb;
  OpenHRP::DynamicsSimulator_var simulator;
  std::string character, rootLink;
  std::vector<std::string> joints;
  std::unique_ptr<client::CoshellClient> coshell;
  std::vector<std::string> watched;
  Connection simulatorState, coshellState;
  std::string decisionState;  // empty: no decision server
  std::string lastStatus, stackText, graphDot;
  Clock::time_point nextSimulatorTry{}, nextCoshellTry{}, nextSlowRead{};
  std::deque<std::pair<Clock::time_point, double>> clock;  // (wall, simulated) over the last second

  CosNaming::NamingContext_var namingRoot() { return coshell::namingRoot(orb, options.namingService); }

  void connectSimulator(WebServer& server) {
    nextSimulatorTry = Clock::now() + kRetryPeriod;
    try {
      CosNaming::NamingContext_var root = namingRoot();
      CORBA::Object_var object = coshell::resolveName(root, simulatorPath);
      OpenHRP::DynamicsSimulator_var found = OpenHRP::DynamicsSimulator::_narrow(object.in());
      if (CORBA::is_nil(found)) throw coshell::CorbaError(options.simulatorName + " is not a DynamicsSimulator");
      OpenHRP::WorldState_var world;
      found->getWorldState(world.out());
      if (world->characterPositions.length() == 0 || world->characterPositions[0].linkNames.length() == 0)
        throw coshell::CorbaError("the simulator has no robot");
      character = world->characterPositions[0].characterName.in();
      rootLink = world->characterPositions[0].linkNames[0].in();
      OpenHRP::StringSequence_var names = found->getCharacterJointNames(character.c_str());
      joints.clear();
      for (CORBA::ULong i = 0; i < names->length(); ++i) joints.emplace_back(names[i].in());
      simulator = found._retn();
      simulatorState = {true, options.simulatorName + " in the naming service at " + options.namingService};
      clock.clear();
      server.publishMessage("hello", helloMessage("live", joints, std::nan("")));
    } catch (const CORBA::Exception& error) {
      simulatorState = {false, "cannot reach " + options.simulatorName + ": " + coshell::describe(error)};
    } catch (const std::exception& error) {
      simulatorState = {false, error.what()};
    }
  }

  // Throws CORBA::Exception when the simulator fails.
  void readSimulator(RobotFrame& frame) {
    frame.sampledAt = wallClockMs();
    OpenHRP::SensorState_var state;
    simulator->getCharacterSensorState(character.c_str(), state.out());
    frame.time = state->time;
    frame.joints.assign(state->q.get_buffer(), state->q.get_buffer() + state->q.length());
    for (CORBA::ULong s = 0; s < std::min<CORBA::ULong>(state->force.length(), 4); ++s) {
      for (CORBA::ULong k = 0; k < std::min<CORBA::ULong>(state->force[s].length(), 6); ++k)
        frame.wrenches[6 * s + k] = state->force[s][k];
    }
    OpenHRP::DblSequence_var pose;
    simulator->getCharacterLinkData(character.c_str(), rootLink.c_str(), OpenHRP::ABS_TRANSFORM, pose.out());
    if (pose->length() == 12) {
      std::array<double, 9> rotation{};
      for (int k = 0; k < 9; ++k) rotation[k] = pose[3 + k];
      const std::array<double, 3> rpy = rollPitchYaw(rotation);
      frame.waist = {pose[0], pose[1], pose[2], rpy[0], rpy[1], rpy[2]};
    }
    OpenHRP::PersonStateSequence_var persons = simulator->getPersons();
    for (CORBA::ULong i = 0; i < persons->length(); ++i) {
      const OpenHRP::PersonState& person = persons[i];
      PersonView& view = frame.persons.emplace_back();
      view.holding = person.holding;
      for (int k = 0; k < 3; ++k) {
        view.hand[k] = person.hand[k];
        view.held[k] = person.held[k];
        view.force[k] = person.force[k];
      }
    }
    const Clock::time_point now = Clock::now();
    clock.emplace_back(now, frame.time);
    while (clock.size() > 2 && now - clock.front().first > std::chrono::seconds(1)) clock.pop_front();
    const double wall = std::chrono::duration<double>(now - clock.front().first).count();
    if (wall > 0.2) frame.realTimeFactor = (frame.time - clock.front().second) / wall;
  }

  bool coshellReachable() {
    if (!coshell) {
      coshell = std::make_unique<client::CoshellClient>(
          client::ClientOptions{.orbArguments = options.orbArguments,
                                .namingService = options.namingService,
                                .namePath = coshellPath,
                                .ior = {},
                                .reconnectTimeout = std::chrono::milliseconds(200)});
    }
    return coshellState.connected || Clock::now() >= nextCoshellTry;
  }
  void coshellLost(const std::string& why) {
    coshellState = {false, why};
    nextCoshellTry = Clock::now() + kRetryPeriod;
  }
  void coshellAnswered() {
    if (!coshellState.connected) coshellState = {true, coshell->target()};
  }

  void readSignals(RobotFrame& frame) {
    bool reachable = coshellReachable();
    for (const std::string& name : watched) {
      SignalValue& signal = frame.signals.emplace_back();
      signal.name = name;
      if (!reachable) continue;
      try {
        signal.value = coshell->readVector(name);
        coshellAnswered();
      } catch (const client::CommandError&) {
        coshellAnswered();  // the signal is not there (yet): an empty block
      } catch (const std::exception& error) {
        coshellLost(error.what());
        reachable = false;
      }
    }
  }

  void readSlowly(WebServer& server) {
    nextSlowRead = Clock::now() + kSlowReadPeriod;
    if (coshellReachable()) {
      try {
        std::string stack;
        try {
          stack = coshell->runAndRead("sot.display");
        } catch (const client::CommandError& error) {
          stack = std::string("no stack: ") + error.what();
        }
        if (stack != stackText) {
          stackText = stack;
          server.publishMessage("stack", "{\"type\":\"stack\",\"text\":" + jsonString(stack) + "}");
        }
        const std::string dot = coshell->runAndRead("pool.graph");
        coshellAnswered();
        if (dot != graphDot) {
          graphDot = dot;
          server.publishMessage("graph", "{\"type\":\"graph\",\"svg\":" + jsonString(drawGraph(dot)) + "}");
        }
      } catch (const client::CommandError&) {
        coshellAnswered();
      } catch (const std::exception& error) {
        coshellLost(error.what());
      }
    }
    decisionState.clear();
    try {
      CosNaming::NamingContext_var root = namingRoot();
      CORBA::Object_var object = coshell::findName(root, decisionPath);
      if (!CORBA::is_nil(object)) {
        Decision::DecisionServer_var decision = Decision::DecisionServer::_narrow(object.in());
        if (!CORBA::is_nil(decision)) {
          Decision::StatusReport_var report = decision->status();
          decisionState = report->stateName.in();
        }
      }
    } catch (const CORBA::Exception&) {
      // No decision server, or one that died: the page shows none.
    } catch (const std::exception&) {
    }
  }

  void publishSignals(WebServer& server) { server.publishMessage("signals", signalsMessage(watched)); }

  void publishStatus(WebServer& server) {
    const std::string status = "{\"type\":\"status\",\"simulator\":" + connectionJson(simulatorState) +
                               ",\"coshell\":" + connectionJson(coshellState) +
                               ",\"decision\":" + (decisionState.empty() ? "null" : jsonString(decisionState)) + "}";
    if (status == lastStatus) return;
    lastStatus = status;
    server.publishMessage("status", status);
  }

  void serveRequests(WebServer& server) {
    std::vector<std::pair<ClientMessage, WebServer::Reply>> pending;
    {
      const std::lock_guard lock(requestsMutex);
      pending.swap(requests);
    }
    for (const auto& request : pending) {
      const ClientMessage& message = request.first;
      const auto error = [&request](const std::string& text) { request.second(errorMessage(text)); };
      if (message.type == "unwatch") {
        std::erase(watched, message.signal);
        publishSignals(server);
        continue;
      }
      // watch: checked by reading it once, with readVector only.
      if (std::find(watched.begin(), watched.end(), message.signal) != watched.end()) continue;
      if (watched.size() >= kMaxWatched) {
        error("cannot watch " + message.signal + ": " + std::to_string(kMaxWatched) + " signals are watched already");
        continue;
      }
      if (!coshellReachable()) {
        error("cannot watch " + message.signal + ": " + coshellState.message);
        continue;
      }
      try {
        coshell->readVector(message.signal);
        coshellAnswered();
        watched.push_back(message.signal);
        publishSignals(server);
      } catch (const client::CommandError& failure) {
        coshellAnswered();
        error("cannot watch " + message.signal + ": " + failure.what());
      } catch (const std::exception& failure) {
        coshellLost(failure.what());
        error("cannot watch " + message.signal + ": " + failure.what());
      }
    }
  }
};

LiveSource::LiveSource(LiveOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {
  const auto path = [](const std::string& name, const char* option) {
    try {
      return coshell::parseNamePath(name);
    } catch (const std::invalid_argument&) {
      throw std::invalid_argument(std::string(option) + ": '" + name + "' is not a name (CONTEXT/.../OBJECT)");
    }
  };
  impl_->simulatorPath = path(impl_->options.simulatorName, "--simulator");
  impl_->coshellPath = path(impl_->options.coshellName, "--coshell");
  impl_->decisionPath = path(impl_->options.decisionName, "--decision");
  impl_->orb = coshell::initOrb(impl_->options.orbArguments);
  for (const std::string& name : impl_->options.signals) {
    if (!isSignalName(name)) throw std::invalid_argument("'" + name + "' is not a signal name (ENTITY.SIGNAL)");
    if (std::find(impl_->watched.begin(), impl_->watched.end(), name) == impl_->watched.end())
      impl_->watched.push_back(name);
  }
}

LiveSource::~LiveSource() = default;

void LiveSource::handle(const ClientMessage& message, const WebServer::Reply& reply) {
  const auto error = [&](const std::string& text) { reply(errorMessage(text)); };
  if (message.type != "watch" && message.type != "unwatch") {
    return error("'" + message.type + "' is not understood by a live viewer (watch or unwatch a signal)");
  }
  if (!isSignalName(message.signal)) {
    return error("'" + message.signal + "' is not a signal name: ENTITY.SIGNAL, e.g. dyn.com");
  }
  const std::lock_guard lock(impl_->requestsMutex);
  if (impl_->requests.size() >= 64) return error("too many requests at once; try again");
  impl_->requests.emplace_back(message, reply);
}

void LiveSource::run(std::stop_token stop, WebServer& server) {
  Impl& d = *impl_;
  d.publishSignals(server);
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / d.options.rate));
  Clock::time_point next = Clock::now();
  while (!stop.stop_requested()) {
    // Nothing a peer does may end the thread (and with it the process): what fails is said, and
    // the next period tries again.
    try {
      d.serveRequests(server);
      if (CORBA::is_nil(d.simulator) && Clock::now() >= d.nextSimulatorTry) d.connectSimulator(server);
      if (!CORBA::is_nil(d.simulator)) {
        RobotFrame frame;
        try {
          d.readSimulator(frame);
          d.readSignals(frame);
          server.publishFrame(encodeFrame(frame));
        } catch (const CORBA::Exception& error) {
          d.simulator = OpenHRP::DynamicsSimulator::_nil();
          d.simulatorState = {false, "lost " + d.options.simulatorName + ": " + coshell::describe(error)};
          d.nextSimulatorTry = Clock::now() + kRetryPeriod;
        }
      }
      if (Clock::now() >= d.nextSlowRead) d.readSlowly(server);
      d.publishStatus(server);
    } catch (const CORBA::Exception& error) {
      std::cerr << "sot-viewer: " << coshell::describe(error) << std::endl;
    } catch (const std::exception& error) {
      std::cerr << "sot-viewer: " << error.what() << std::endl;
    }
    next += period;
    const Clock::time_point now = Clock::now();
    if (next < now) next = now;  // late (a slow peer): no burst to catch up
    std::this_thread::sleep_until(next);
  }
}

}  // namespace sot::viewer
