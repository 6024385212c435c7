// The SOT_Server_Command servant: each operation becomes a job on the engine's queue.
#pragma once

#include <sot/coshell/coshell_entity.hh>
#include <sot/script/interpreter.hh>

#include "SOT_Server_Command.hh"

#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <string>

namespace sot::coshell {

class CommandServant final : public POA_CorbaServer::SOT_Server_Command {
 public:
  using CharSeq = CorbaServer::SOT_Server_Command::CharSeq;
  using DoubleSeq = CorbaServer::SOT_Server_Command::DoubleSeq;
  using DoubleSeq_var = CorbaServer::SOT_Server_Command::DoubleSeq_var;

  // `caller`: Operator (sot/coshell) or Observer (sot/coshell-observer), for every command it runs.
  // `requiredEndpoint`: if not empty, calls that did not come through a local endpoint beginning
  // so ("giop:unix:") are refused with NO_PERMISSION.
  CommandServant(graph::Engine& engine, script::Interpreter& interpreter, std::function<void()> wake,
                 std::string entityName, graph::Caller caller = graph::Caller::Operator,
                 std::string requiredEndpoint = {});

  CORBA::Boolean _dispatch(omniCallHandle& call) override;

  void run(const CharSeq& cmd) override;
  void runAndRead(const CharSeq& cmd, CorbaServer::SOT_Server_Command::StringStreamer_out os) override;
  void readVector(const CharSeq& signalName, CorbaServer::SOT_Server_Command::DoubleSeq_out value) override;
  CORBA::Long createOutputVectorSignal(const CharSeq& signalNameCorba) override;
  CORBA::Long createInputVectorSignal(const CharSeq& signalNameCorba) override;
  void readInputVectorSignal(CORBA::Long signalRank, CorbaServer::SOT_Server_Command::DoubleSeq_out value) override;
  void writeOutputVectorSignal(CORBA::Long signalRank, const DoubleSeq& value) override;

 private:
  std::future<std::string> post(graph::Engine::Job job, std::size_t bytes);
  // Posts, waits, and turns a failure into CommandFailed (located in `commandText` if any).
  // `bytes`: what the job carries, counted against the loop's queue bound.
  std::string onGraph(graph::Engine::Job job, const std::string& commandText = {}, std::size_t bytes = 0);
  // From now on the tick copies `signal` for readVector and `get` (graph thread).
  void watch(graph::TypedSignal<graph::Vector>& signal);
  // The current copy of vector signal `path`, if the tick holds one (any thread).
  bool readCopy(const std::string& path, graph::Vector& out);
  // After a job that ran `text`, counted as structure change `at`, the only one since the call
  // began: keeps what it printed if it describes the graph, carries the answers kept over it if it
  // only read (graph thread).
  void keepOrCarry(const std::string& text, const std::string& printed, std::uint64_t at);
  // The answer kept for `text`, if it still holds (any thread).
  std::shared_ptr<const std::string> keptAnswer(const std::string& text);

  graph::Engine& engine_;
  script::Interpreter& interpreter_;
  std::mutex tablesMutex_;                // of the two pointers below
  std::shared_ptr<VectorProbes> probes_;  // the coshell entity's, once a read found it
  std::shared_ptr<KeptAnswers> answers_;  // the coshell entity's, once an answer was kept
  std::function<void()> wake_;
  std::string entityName_;
  graph::Caller caller_;
  std::string requiredEndpoint_;
};

}  // namespace sot::coshell
