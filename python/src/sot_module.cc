// The native part of the Python package `sot` (module sot._sot): the coshell client, the planner
// client, an engine in the Python process, and the script language's literals. The pure-Python
// part (python/sot/) builds the object API on these.
#include <sot/client/completer.hh>
#include <sot/client/coshell_client.hh>
#include <sot/coshell/naming.hh>
#include <sot/coshell/orb.hh>
#include <sot/coshell/orb_arguments.hh>
#include <sot/graph/value_text.hh>
#include <sot/script/interpreter.hh>

#include "PathPlanner.hh"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <mutex>
#include <string>
#include <vector>

namespace py = pybind11;

namespace sot::python {
namespace {

// The process has one ORB, whose NameService is the first naming service asked for: a client of
// another one would silently reach the first.
std::mutex orbMutex;
std::string orbNaming;

coshell::OrbArguments clientOrb(const std::string& naming) {
  coshell::OrbArguments orb;
  try {
    orb = coshell::splitOrbArguments({"python", "--naming", naming}, coshell::OrbRole::Client);
  } catch (const std::invalid_argument& error) {
    throw py::value_error(error.what());
  }
  const std::lock_guard lock(orbMutex);
  if (orbNaming.empty()) orbNaming = naming;
  if (orbNaming != naming) {
    throw py::value_error("this Python process reaches the naming service at " + orbNaming +
                          " (one per process: the ORB's NameService is set once); start another process for " + naming);
  }
  return orb;
}

std::vector<std::string> namePath(const std::string& name) {
  try {
    return coshell::parseNamePath(name);
  } catch (const std::invalid_argument& error) {
    throw py::value_error(error.what());
  }
}

py::array_t<double> toArray(const std::vector<double>& values) {
  py::array_t<double> array(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), array.mutable_data());
  return array;
}

// A 1-D array of doubles (converted from any sequence of numbers), or ValueError.
std::vector<double> toVector(const py::object& value, const char* what) {
  const auto array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!array || array.ndim() != 1) throw py::value_error(std::string(what) + " must be a 1-D sequence of numbers");
  return {array.data(), array.data() + array.size()};
}

graph::SignalType typeNamed(const std::string& name) {
  for (int i = 0; i <= static_cast<int>(graph::SignalType::EntityRef); ++i) {
    const auto type = static_cast<graph::SignalType>(i);
    if (graph::typeName(type) == name) return type;
  }
  throw py::value_error("unknown signal type '" + name + "'");
}

// A value printed by `get` (the script's literal syntax), as Python has it: numbers, bool,
// 1-D arrays for vectors, 2-D for matrices and homogeneous matrices, text for the rest.
py::object parseLiteral(const std::string& typeName, const std::string& text) {
  const graph::SignalType type = typeNamed(typeName);
  if (type == graph::SignalType::Flags || type == graph::SignalType::String || type == graph::SignalType::EntityRef)
    return py::str(text);
  graph::Value value;
  try {
    value = graph::parseValue(type, text, nullptr);
  } catch (const graph::GraphError& error) {
    throw py::value_error(error.what());
  }
  switch (type) {
    case graph::SignalType::Double: return py::float_(std::get<double>(value));
    case graph::SignalType::Int: return py::int_(std::get<int>(value));
    case graph::SignalType::Bool: return py::bool_(std::get<bool>(value));
    case graph::SignalType::Vector: {
      const graph::Vector& v = std::get<graph::Vector>(value);
      return toArray(std::vector<double>(v.data(), v.data() + v.size()));
    }
    default: {
      const graph::Matrix m = type == graph::SignalType::Matrix ? std::get<graph::Matrix>(value)
                                                                : graph::Matrix(std::get<graph::Homogeneous>(value));
      py::array_t<double> array({m.rows(), m.cols()});
      for (Eigen::Index r = 0; r < m.rows(); ++r)
        for (Eigen::Index c = 0; c < m.cols(); ++c) array.mutable_at(r, c) = m(r, c);
      return array;
    }
  }
}

bool plainWord(const std::string& text) {
  if (text.empty()) return false;
  for (const char c : text) {
    const bool plain = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-' || c == '+' ||
                       c == '*' || c == '/' || c == ':' || c == ',' || c == '(' || c == ')' || c == '[' || c == ']';
    if (!plain) return false;
  }
  return true;
}

// One word of a script line for a Python value: numbers in their shortest exact form, bool as
// true/false, a 1-D sequence as a vector literal, a 2-D one as a matrix literal, text as it is
// when it is one plain word, else quoted (so that a blank, a '#' or a line break stays inside
// the word: a Python string can never make a second command).
std::string formatWord(const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(value)) return py::str(value).cast<std::string>();
  if (py::isinstance<py::float_>(value)) return graph::formatNumber(value.cast<double>());
  if (py::isinstance<py::str>(value)) {
    const std::string text = value.cast<std::string>();
    return plainWord(text) ? text : graph::quoteText(text);
  }
  const auto array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!array) {
    throw py::type_error("cannot write a " + py::str(py::type::of(value).attr("__name__")).cast<std::string>() +
                         " in a script line: give a number, a bool, a string or a sequence of numbers");
  }
  if (array.ndim() == 0) return graph::formatNumber(*array.data());
  if (array.ndim() == 1)
    return graph::formatValue(graph::Vector(Eigen::Map<const graph::Vector>(array.data(), array.size())));
  if (array.ndim() != 2)
    throw py::value_error("a signal value has 1 or 2 dimensions, not " + std::to_string(array.ndim()));
  graph::Matrix m(array.shape(0), array.shape(1));
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c) m(r, c) = array.at(r, c);
  return graph::formatValue(m);
}

struct SignalInfo {
  std::string name;
  bool input;
  std::string type;
};

std::vector<SignalInfo> signalsOf(const std::string& text) {
  std::vector<SignalInfo> out;
  for (client::SignalEntry& e : client::signalEntriesOf(text)) out.push_back({e.name, e.input, e.type});
  return out;
}

// The coshell client, one call at a time (a mutex: Python threads may share it), the GIL released
// while it waits on the network.
class Coshell {
 public:
  Coshell(const std::string& naming, const std::string& name, double reconnectTimeout)
      : client_(options(naming, name, reconnectTimeout)) {}

  void connect() {
    call([&] { client_.connect(); });
  }
  void run(const std::string& command) {
    call([&] { client_.run(command); });
  }
  std::string runAndRead(const std::string& command) {
    std::string out;
    call([&] { out = client_.runAndRead(command); });
    return out;
  }
  py::array_t<double> readVector(const std::string& signal) {
    std::vector<double> values;
    call([&] { values = client_.readVector(signal); });
    return toArray(values);
  }
  int createOutputVectorSignal(const std::string& signal) {
    int rank = 0;
    call([&] { rank = client_.createOutputVectorSignal(signal); });
    return rank;
  }
  int createInputVectorSignal(const std::string& signal) {
    int rank = 0;
    call([&] { rank = client_.createInputVectorSignal(signal); });
    return rank;
  }
  void writeOutputVectorSignal(int rank, const py::object& value) {
    const std::vector<double> values = toVector(value, "the value");
    call([&] { client_.writeOutputVectorSignal(rank, values); });
  }
  py::array_t<double> readInputVectorSignal(int rank) {
    std::vector<double> values;
    call([&] { values = client_.readInputVectorSignal(rank); });
    return toArray(values);
  }
  std::string target() const { return client_.target(); }
  int reconnections() const { return client_.reconnections(); }

  // For the benchmark: `count` calls from C++ (`read_vector` of `argument`, or `run_and_read` of
  // it), the seconds they took: the C++ client's figure beside the Python one, same run.
  double timeCalls(const std::string& operation, const std::string& argument, int count) {
    if (operation != "read_vector" && operation != "run_and_read")
      throw py::value_error("operation must be 'read_vector' or 'run_and_read'");
    const bool read = operation == "read_vector";
    std::chrono::steady_clock::duration took{};
    call([&] {
      const auto start = std::chrono::steady_clock::now();
      for (int i = 0; i < count; ++i) {
        if (read) {
          client_.readVector(argument);
        } else {
          client_.runAndRead(argument);
        }
      }
      took = std::chrono::steady_clock::now() - start;
    });
    return std::chrono::duration<double>(took).count();
  }

 private:
  static client::ClientOptions options(const std::string& naming, const std::string& name, double reconnectTimeout) {
    if (!(reconnectTimeout >= 0 && reconnectTimeout <= 3600))
      throw py::value_error("reconnect_timeout must be 0 to 3600 seconds");
    const coshell::OrbArguments orb = clientOrb(naming);
    return {.orbArguments = orb.orb,
            .namingService = orb.namingService,
            .namePath = namePath(name),
            .ior = {},
            .reconnectTimeout = std::chrono::milliseconds(static_cast<long>(reconnectTimeout * 1000))};
  }
  template <class F> void call(F&& f) {
    const py::gil_scoped_release released;
    const std::lock_guard lock(mutex_);
    f();
  }

  std::mutex mutex_;
  client::CoshellClient client_;
};

// The planner answered that it cannot plan (PathPlanner::PlanningFailed).
class PlanningRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The footstep planner (PathPlanner.idl) through the naming service.
class Planner {
 public:
  Planner(const std::string& naming, const std::string& name) : naming_(naming), path_(namePath(name)) {
    orb_ = coshell::initOrb(clientOrb(naming).orb);
  }

  py::dict planToPerson(const std::vector<double>& start, const std::vector<double>& person, double distance,
                        const std::string& firstFoot) {
    const PathPlanner::Pose2D from = pose(start, "start"), to = pose(person, "person");
    const PathPlanner::FirstFoot leading = foot(firstFoot);
    PathPlanner::Plan_var plan;
    std::string failure;
    bool refusedByPlanner = false;
    {
      const py::gil_scoped_release released;
      try {
        if (CORBA::is_nil(planner_)) find();
        plan = planner_->planToPerson(from, to, distance, leading);
      } catch (const PathPlanner::PlanningFailed& refused) {
        failure = "the planner refused: " + std::string(refused.message.in());
        refusedByPlanner = true;
      } catch (const CORBA::Exception& error) {
        planner_ = PathPlanner::Planner::_nil();
        failure =
            "the planner " + coshell::formatNamePath(path_) + " at " + naming_ + " failed: " + coshell::describe(error);
      } catch (const std::exception& error) {
        planner_ = PathPlanner::Planner::_nil();
        failure = error.what();
      }
    }
    if (refusedByPlanner) throw PlanningRefused(failure);
    if (!failure.empty()) throw sot::client::ConnectionError(failure);
    py::list steps;
    for (CORBA::ULong i = 0; i < plan->steps.length(); ++i)
      steps.append(py::make_tuple(plan->steps[i].dx, plan->steps[i].dy, plan->steps[i].dtheta));
    py::dict result;
    result["steps"] = steps;
    result["goal"] = py::make_tuple(plan->goal.x, plan->goal.y, plan->goal.yaw);
    return result;
  }

 private:
  static PathPlanner::Pose2D pose(const std::vector<double>& p, const char* what) {
    if (p.size() != 3 || !std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw py::value_error(std::string(what) + " must be 3 finite numbers: x, y (m), yaw (rad)");
    return {p[0], p[1], p[2]};
  }
  static PathPlanner::FirstFoot foot(const std::string& name) {
    if (name == "auto") return PathPlanner::AUTO;
    if (name == "right") return PathPlanner::RIGHT;
    if (name == "left") return PathPlanner::LEFT;
    throw py::value_error("first_foot must be 'auto', 'right' or 'left', not '" + name + "'");
  }
  void find() {
    CosNaming::NamingContext_var root = coshell::namingRoot(orb_, naming_);
    CORBA::Object_var object = coshell::resolveName(root, path_);
    planner_ = PathPlanner::Planner::_narrow(object);
    if (CORBA::is_nil(planner_))
      throw std::runtime_error("'" + coshell::formatNamePath(path_) + "' in the naming service is not a planner");
  }

  std::string naming_;
  std::vector<std::string> path_;
  CORBA::ORB_var orb_;
  PathPlanner::Planner_var planner_;
};

// An engine in the Python process, run through the script interpreter (no CORBA, no loop).
class LocalEngine {
 public:
  LocalEngine() : interpreter_(engine_) {}
  std::string runAndRead(const std::string& text) { return interpreter_.runText(text, "<python>"); }
  void tick(long count) {
    if (count < 0 || count > 100000000) throw py::value_error("tick: count must be 0 to 1e8");
    const py::gil_scoped_release released;
    for (long i = 0; i < count; ++i) engine_.tick();
  }
  std::int64_t time() const { return engine_.time(); }
  std::uint64_t tickErrors() const { return engine_.tickErrors(); }
  std::string lastTickError() const { return engine_.lastTickError(); }

 private:
  graph::Engine engine_;
  script::Interpreter interpreter_;
};

}  // namespace
}  // namespace sot::python

PYBIND11_MODULE(_sot, m) {
  using namespace sot::python;
  m.doc() = "the native part of sot: the coshell and planner clients, a local engine, literals";
  static py::exception<sot::client::CommandError> commandFailed(m, "CommandFailed");
  static py::exception<sot::client::ConnectionError> connectionFailed(m, "ConnectionFailed");
  static py::exception<PlanningRefused> planningFailed(m, "PlanningFailed");
  // By value: the type of pybind11's translators.
  py::register_exception_translator([](std::exception_ptr p) {  // NOLINT(performance-unnecessary-value-param)
    try {
      if (p) std::rethrow_exception(p);
    } catch (const sot::client::CommandError& e) {
      commandFailed(e.what());
    } catch (const sot::client::ConnectionError& e) {
      connectionFailed(e.what());
    } catch (const sot::graph::GraphError& e) {
      commandFailed(e.what());
    } catch (const PlanningRefused& e) {
      planningFailed(e.what());
    }
  });

  py::class_<Coshell>(m, "Coshell")
      .def(py::init<const std::string&, const std::string&, double>(), py::arg("naming"), py::arg("name"),
           py::arg("reconnect_timeout"))
      .def("connect", &Coshell::connect)
      .def("run", &Coshell::run, py::arg("command"))
      .def("run_and_read", &Coshell::runAndRead, py::arg("command"))
      .def("read_vector", &Coshell::readVector, py::arg("signal"))
      .def("create_output_vector_signal", &Coshell::createOutputVectorSignal, py::arg("signal"))
      .def("create_input_vector_signal", &Coshell::createInputVectorSignal, py::arg("signal"))
      .def("write_output_vector_signal", &Coshell::writeOutputVectorSignal, py::arg("rank"), py::arg("value"))
      .def("read_input_vector_signal", &Coshell::readInputVectorSignal, py::arg("rank"))
      .def("_time_calls", &Coshell::timeCalls, py::arg("operation"), py::arg("argument"), py::arg("count"))
      .def_property_readonly("target", &Coshell::target)
      .def_property_readonly("reconnections", &Coshell::reconnections);

  py::class_<Planner>(m, "Planner")
      .def(py::init<const std::string&, const std::string&>(), py::arg("naming"), py::arg("name"))
      .def("plan_to_person", &Planner::planToPerson, py::arg("start"), py::arg("person"), py::arg("distance"),
           py::arg("first_foot") = "auto");

  py::class_<LocalEngine>(m, "LocalEngine")
      .def(py::init<>())
      .def("run_and_read", &LocalEngine::runAndRead, py::arg("command"))
      .def("tick", &LocalEngine::tick, py::arg("count") = 1)
      .def_property_readonly("time", &LocalEngine::time)
      .def_property_readonly("tick_errors", &LocalEngine::tickErrors)
      .def_property_readonly("last_tick_error", &LocalEngine::lastTickError);

  py::class_<SignalInfo>(m, "SignalInfo")
      .def_readonly("name", &SignalInfo::name)
      .def_readonly("input", &SignalInfo::input)
      .def_readonly("type", &SignalInfo::type);
  m.def("signals_of", &signalsOf, py::arg("signals_text"), "the entries of an `E.signals` answer");
  m.def("entity_names_of", &sot::client::entityNamesOf, py::arg("pool_list"), "the names in a `pool.list` answer");
  m.def("command_names_of", &sot::client::commandNamesOf, py::arg("help_text"), "the commands in an `E.help` answer");
  m.def("parse_literal", &parseLiteral, py::arg("type"), py::arg("text"), "a value printed by `get`, as Python has it");
  m.def("format_word", &formatWord, py::arg("value"), "a Python value as one word of a script line");
}
