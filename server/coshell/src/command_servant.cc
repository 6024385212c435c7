#include "command_servant.hh"

#include <sot/coshell/coshell_entity.hh>
#include <sot/graph/pool.hh>
#include <sot/graph/value_text.hh>

#include <omniORB4/callHandle.h>

#include <cstring>
#include <iostream>
#include <optional>
#include <sstream>
#include <string_view>

namespace sot::coshell {
namespace {

// A command's text, or a name, as long as it may be. A command runs whole between two ticks, and
// reading one costs some 10 ns a byte: 256 KiB keeps the longest under 3 ms, and the longest
// scripts sent whole are a few kilobytes. A name is of a name's size.
constexpr CORBA::ULong kMaxCommandBytes = 256u << 10;
constexpr CORBA::ULong kMaxNameBytes = 1024;

std::string textOf(const CommandServant::CharSeq& chars, CORBA::ULong limit, const char* what) {
  if (chars.length() > limit) {
    throw CorbaServer::CommandFailed(("the " + std::string(what) + " has " + std::to_string(chars.length()) +
                                      " bytes, more than the " + std::to_string(limit) + " a coshell accepts")
                                         .c_str());
  }
  return std::string(reinterpret_cast<const char*>(chars.get_buffer()), chars.length());
}

std::string commandOf(const CommandServant::CharSeq& chars) { return textOf(chars, kMaxCommandBytes, "command"); }
std::string nameOf(const CommandServant::CharSeq& chars) { return textOf(chars, kMaxNameBytes, "signal name"); }

bool isOneLine(const std::string& text) {
  const std::size_t newline = text.find('\n');
  return newline == std::string::npos || newline + 1 == text.size();
}

// ENTITY.SIGNAL when `text` is one line of exactly `get ENTITY.SIGNAL` (two names): the one command
// answered from the tick's copy without going through the loop, when the tick copies that signal.
std::optional<std::string> plainGet(const std::string& text) {
  if (!isOneLine(text)) return std::nullopt;
  std::istringstream words(text);
  std::string verb, path, more;
  if (!(words >> verb >> path) || verb != "get" || (words >> more)) return std::nullopt;
  const std::size_t dot = path.find('.');
  if (dot == std::string::npos || !graph::isValidEntityName(std::string_view(path).substr(0, dot)) ||
      !graph::isValidEntityName(std::string_view(path).substr(dot + 1)))
    return std::nullopt;
  return path;
}

// A one-line command needs no "<coshell>:1: " in front of its error; a script sent whole does.
std::string errorText(const std::exception& error, const std::string& text) {
  if (const auto* scriptError = dynamic_cast<const script::ScriptError*>(&error)) {
    if (scriptError->chain().size() == 1 && isOneLine(text)) return scriptError->message();
  }
  return error.what();
}

CoshellEntity& coshellEntity(graph::Engine& engine, const std::string& name) {
  auto* entity = dynamic_cast<CoshellEntity*>(engine.pool().find(name));
  if (!entity) throw graph::GraphError("there is no coshell entity '" + name + "' in the pool (was it destroyed?)");
  return *entity;
}

// `run` raises no CommandFailed (the IDL is OpenHRP's): it refuses with IMP_LIMIT, the reason on
// the server's log.
[[noreturn]] void refuseRun(const std::string& why) {
  std::cerr << "coshell run: refused: " << why << std::endl;
  throw CORBA::IMP_LIMIT(0, CORBA::COMPLETED_NO);
}

CorbaServer::SOT_Server_Command::StringStreamer* streamOf(const std::string& output) {
  auto* stream = new CorbaServer::SOT_Server_Command::StringStreamer(static_cast<CORBA::ULong>(output.size()));
  stream->length(static_cast<CORBA::ULong>(output.size()));
  if (!output.empty()) std::memcpy(stream->get_buffer(), output.data(), output.size());
  return stream;
}

void copyInto(const graph::Vector& v, CommandServant::DoubleSeq& out) {
  out.length(static_cast<CORBA::ULong>(v.size()));
  if (v.size() > 0) std::memcpy(out.get_buffer(), v.data(), sizeof(double) * static_cast<std::size_t>(v.size()));
}

}  // namespace

CommandServant::CommandServant(graph::Engine& engine, script::Interpreter& interpreter, std::function<void()> wake,
                               std::string entityName, graph::Caller caller, std::string requiredEndpoint)
    : engine_(engine),
      interpreter_(interpreter),
      wake_(std::move(wake)),
      entityName_(std::move(entityName)),
      caller_(caller),
      requiredEndpoint_(std::move(requiredEndpoint)) {}

CORBA::Boolean CommandServant::_dispatch(omniCallHandle& call) {
  // An in-process call has no endpoint: it comes from the process itself.
  const char* endpoint = call.myaddress();
  if (!requiredEndpoint_.empty() && endpoint && std::string_view(endpoint).rfind(requiredEndpoint_, 0) != 0) {
    throw CORBA::NO_PERMISSION(0, CORBA::COMPLETED_NO);
  }
  return POA_CorbaServer::SOT_Server_Command::_dispatch(call);
}

std::future<std::string> CommandServant::post(graph::Engine::Job job, std::size_t bytes) {
  std::future<std::string> result = engine_.post(std::move(job), bytes);
  if (wake_) wake_();
  return result;
}

std::string CommandServant::onGraph(graph::Engine::Job job, const std::string& commandText, std::size_t bytes) {
  try {
    return post(
               [this, job = std::move(job)] {
                 const graph::Engine::CallerScope as(engine_, caller_);
                 return job();
               },
               bytes)
        .get();
  } catch (const std::exception& error) {
    throw CorbaServer::CommandFailed(errorText(error, commandText).c_str());
  }
}

void CommandServant::run(const CharSeq& cmd) {
  // Nobody waits for this future: the job reports its own failure. The loop is not woken: the
  // command runs, in order, before the next tick or with the next call that wakes the loop.
  // Waking a real-time loop would preempt this thread and make the caller wait for the job.
  // The job holds the interpreter, not this servant: it may run after the servant is released.
  if (cmd.length() > kMaxCommandBytes) {
    refuseRun("the command has " + std::to_string(cmd.length()) + " bytes, more than the " +
              std::to_string(kMaxCommandBytes) + " a coshell accepts");
  }
  std::string text = commandOf(cmd);
  const std::size_t bytes = text.size();
  try {
    engine_.post(
        [&engine = engine_, &interpreter = interpreter_, caller = caller_, text = std::move(text)] {
          const graph::Engine::CallerScope as(engine, caller);
          try {
            interpreter.runText(text, "<coshell>");
          } catch (const std::exception& error) {
            std::cerr << "coshell run: " << errorText(error, text) << std::endl;
          }
          return std::string();
        },
        bytes);
  } catch (const std::exception& busy) {
    refuseRun(busy.what());
  }
}

void CommandServant::runAndRead(const CharSeq& cmd, CorbaServer::SOT_Server_Command::StringStreamer_out os) {
  const std::string text = commandOf(cmd);
  // `get E.SIG` of a vector the tick copies is answered from the copy while it is current, as
  // readVector is: nothing posted since (by any client) and no tick begun, so it shows every
  // command sent before it, and the loop never waits for it. Text that only describes the graph
  // (`help`, `pool.list`) is answered from the answer kept after it went through the loop, while
  // nothing was posted since but reads. Anything else, a first `get` (which asks for the copy)
  // and a first description, go through the loop.
  const std::optional<std::string> getPath = plainGet(text);
  if (graph::Vector copy; getPath && readCopy(*getPath, copy)) {
    os = streamOf(graph::formatValue(copy) + "\n");
    return;
  }
  if (const std::shared_ptr<const std::string> kept = keptAnswer(text)) {
    os = streamOf(*kept);
    return;
  }
  const std::uint64_t before = engine_.structureChanges();
  os = streamOf(onGraph(
      [&] {
        std::string printed = interpreter_.runText(text, "<coshell>");
        if (getPath) {  // it printed: the signal exists
          graph::SignalBase& signal = engine_.pool().signal(*getPath);
          if (signal.type() == graph::SignalType::Vector)
            watch(static_cast<graph::TypedSignal<graph::Vector>&>(signal));
        } else if (engine_.structureChanges() == before + 1 && engine_.loopOwned()) {
          // This job is the one change counted since `before`: every job posted before it has run
          // and none after, so what it saw holds until the next. Nothing is kept with no loop:
          // scripts may then change the graph without a job.
          keepOrCarry(text, printed, before + 1);
        }
        return printed;
      },
      text, text.size()));
}

void CommandServant::readVector(const CharSeq& signalName, CorbaServer::SOT_Server_Command::DoubleSeq_out value) {
  const std::string name = nameOf(signalName);
  DoubleSeq_var result = new DoubleSeq;
  if (graph::Vector copy; readCopy(name, copy)) {
    copyInto(copy, result.inout());
    value = result._retn();
    return;
  }
  onGraph([&] {
    graph::SignalBase& signal = engine_.pool().signal(name);
    if (signal.type() != graph::SignalType::Vector) {
      throw graph::GraphError("readVector: " + name + " is a " + std::string(graph::typeName(signal.type())) +
                              ", not a vector");
    }
    auto& vectorSignal = static_cast<graph::TypedSignal<graph::Vector>&>(signal);
    copyInto(vectorSignal.get(engine_.time()), result.inout());
    watch(vectorSignal);
    return std::string();
  });
  value = result._retn();
}

bool CommandServant::readCopy(const std::string& path, graph::Vector& out) {
  std::shared_ptr<VectorProbes> probes;
  {
    std::lock_guard lock(tablesMutex_);
    probes = probes_;
  }
  return probes && probes->read(path, engine_, out);
}

void CommandServant::watch(graph::TypedSignal<graph::Vector>& signal) {
  if (auto* entity = dynamic_cast<CoshellEntity*>(engine_.pool().find(entityName_))) {
    entity->watch(signal);
    std::lock_guard lock(tablesMutex_);
    probes_ = entity->probes();
  }
}

std::shared_ptr<const std::string> CommandServant::keptAnswer(const std::string& text) {
  std::shared_ptr<KeptAnswers> answers;
  {
    std::lock_guard lock(tablesMutex_);
    answers = answers_;
  }
  return answers ? answers->find(text, engine_.structureChanges()) : nullptr;
}

void CommandServant::keepOrCarry(const std::string& text, const std::string& printed, std::uint64_t at) {
  const graph::Effect effect = interpreter_.effectOf(text);
  if (effect == graph::Effect::Changes) return;
  auto* entity = dynamic_cast<CoshellEntity*>(engine_.pool().find(entityName_));
  if (!entity) return;
  std::shared_ptr<KeptAnswers> answers = entity->answers();
  if (effect == graph::Effect::Describes) {
    answers->keep(text, printed, at);
  } else {
    answers->carryTo(at);
  }
  std::lock_guard lock(tablesMutex_);
  answers_ = std::move(answers);
}

CORBA::Long CommandServant::createOutputVectorSignal(const CharSeq& signalNameCorba) {
  const std::string name = nameOf(signalNameCorba);
  int rank = -1;
  onGraph([&] {
    engine_.checkMayChange("createOutputVectorSignal");
    rank = coshellEntity(engine_, entityName_).createOutputVectorSignal(name);
    return std::string();
  });
  return rank;
}

CORBA::Long CommandServant::createInputVectorSignal(const CharSeq& signalNameCorba) {
  const std::string name = nameOf(signalNameCorba);
  int rank = -1;
  onGraph([&] {
    engine_.checkMayChange("createInputVectorSignal");
    rank = coshellEntity(engine_, entityName_).createInputVectorSignal(name);
    return std::string();
  });
  return rank;
}

void CommandServant::readInputVectorSignal(CORBA::Long signalRank,
                                           CorbaServer::SOT_Server_Command::DoubleSeq_out value) {
  DoubleSeq_var result = new DoubleSeq;
  onGraph([&] {
    copyInto(coshellEntity(engine_, entityName_).readInputVectorSignal(signalRank, engine_.time()), result.inout());
    return std::string();
  });
  value = result._retn();
}

void CommandServant::writeOutputVectorSignal(CORBA::Long signalRank, const DoubleSeq& value) {
  constexpr CORBA::ULong kMaxVectorSize = 100000;
  if (value.length() > kMaxVectorSize) {
    throw CorbaServer::CommandFailed(("writeOutputVectorSignal: " + std::to_string(value.length()) +
                                      " values, more than the " + std::to_string(kMaxVectorSize) + " a signal may hold")
                                         .c_str());
  }
  const graph::Vector v =
      Eigen::Map<const graph::Vector>(value.get_buffer(), static_cast<Eigen::Index>(value.length()));
  onGraph([&] {
    engine_.checkMayChange("writeOutputVectorSignal");
    coshellEntity(engine_, entityName_).writeOutputVectorSignal(signalRank, v);
    return std::string();
  });
}

}  // namespace sot::coshell
