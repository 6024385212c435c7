// The `coshell` entity: the vector signals that CORBA clients create, write and read.
//
//   createOutputVectorSignal NAME → coshell.NAME, an output the graph plugs from, written by clients
//   createInputVectorSignal NAME  → coshell.NAME, an input the graph plugs into, read by clients
//
// Ranks count outputs and inputs separately, from 0, in order of creation.
//
// It also keeps readVector's probes: each vector signal a client reads is plugged into an input
// `probeN` of this entity and copied at the end of every tick, after every other entity, so that
// the next reads are answered from the copy without waiting for the loop (the paper's "readVector
// acts as probe"). A copy is used only while nothing happened since it was taken (no job posted,
// no new tick: Engine::changes), so a read still sees every command sent before it. A probe
// nobody reads for kIdleTicks stops being copied; `probes` lists them.
//
// And the answers kept for runAndRead: text that only describes the graph (help, pool.list: see
// Interpreter::effectOf) is answered again from its first answer, without the loop, until a
// command that may change the graph is posted; `answers` counts them.
#pragma once

#include <sot/graph/entity.hh>

#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

namespace sot::coshell {

// The copies, shared between the entity (which fills them in its tick) and the servants (which
// read them from CORBA threads). The tick never waits for a reader: it skips a tick's copy when
// a reader holds the lock, and the copies are then not current until the next tick.
class VectorProbes {
 public:
  static constexpr graph::Time kIdleTicks = 1000;
  static constexpr std::size_t kMaxProbes = 64;

  // Copies the value of signal `path` into `out` if a current copy of it is held.
  bool read(const std::string& path, const graph::Engine& engine, graph::Vector& out);

 private:
  friend class CoshellEntity;
  struct Probe {
    std::string path;
    graph::Input<graph::Vector>* input = nullptr;
    // What `input` was plugged into, compared (never read) in the tick: a script that unplugs or
    // re-plugs the probe, or the signal's end, stops the copying.
    const graph::SignalBase* source = nullptr;
    graph::Vector value;
    std::uint64_t copiedAt = 0;  // Engine::tickChanges() of the copy; 0: none current
    graph::Time lastRead = 0;
    long answered = 0;  // reads answered from the copy
    long missed = 0;    // reads that had to go through the loop
  };
  std::mutex mutex_;
  std::vector<Probe> probes_;
};

// The answers to texts that only describe the graph, by exact text, shared between the entity
// and the servants. They hold for one value of Engine::structureChanges: once a job is posted they
// are stale, so an answer given from them still shows every command sent before the call, unless
// that job is known to have changed nothing (a description, a read), which carries them over to
// the next value. The loop never waits for a reader: it keeps or carries nothing while one holds
// the lock (the answers are then stale, and the next calls go through the loop).
class KeptAnswers {
 public:
  static constexpr std::size_t kMaxAnswers = 64;
  static constexpr std::size_t kMaxBytes = std::size_t{4} << 20;  // of the texts and answers together

  // The answer to `text` if one is kept for `structureChanges` (any thread).
  std::shared_ptr<const std::string> find(const std::string& text, std::uint64_t structureChanges);
  // The job counted as structure change `at` changed nothing: what held at `at - 1` holds at
  // `at` (graph thread).
  void carryTo(std::uint64_t at);
  // The same, and keeps `answer` to `text`, what that job printed; the answers kept at another
  // value go (graph thread).
  void keep(const std::string& text, std::string answer, std::uint64_t at);

 private:
  friend class CoshellEntity;
  std::mutex mutex_;
  std::uint64_t keptAt_ = 0;
  std::unordered_map<std::string, std::shared_ptr<const std::string>> answers_;
  std::size_t bytes_ = 0;
  long answered_ = 0;  // calls answered from a kept answer
  long kept_ = 0;      // answers kept, each after going through the loop
};

class CoshellEntity final : public graph::Entity {
 public:
  explicit CoshellEntity(std::string name = "coshell");
  ~CoshellEntity() override;

  // After every other entity (the Tracer is 1000): the copies hold the tick's final values.
  int tickPriority() const override { return 2000; }
  void onTick(graph::Time t) override;
  // Called by readVector on the loop thread after a read that went through it: from now on the
  // signal is copied every tick (unless kMaxProbes are taken, a reader holds the lock, or a
  // script made the signal read the probe, which then cannot be plugged back into it).
  void watch(graph::TypedSignal<graph::Vector>& signal);
  const std::shared_ptr<VectorProbes>& probes() const { return probes_; }
  const std::shared_ptr<KeptAnswers>& answers() const { return answers_; }

  // The rank of the new signal, or of the existing one when NAME is already an output (an input).
  // Throws GraphError when NAME is not an identifier or is a signal of the other direction.
  int createOutputVectorSignal(const std::string& name);
  int createInputVectorSignal(const std::string& name);

  // Throws GraphError on a rank that was never returned.
  void writeOutputVectorSignal(int rank, const graph::Vector& value);
  const graph::Vector& readInputVectorSignal(int rank, graph::Time t);

 private:
  struct WrittenOutput {
    graph::Output<graph::Vector>* signal = nullptr;
    graph::Vector value;
    bool written = false;
  };
  void checkRank(int rank, std::size_t count, const char* what) const;

  std::vector<WrittenOutput> outputs_;
  std::vector<graph::Input<graph::Vector>*> inputs_;
  std::shared_ptr<VectorProbes> probes_ = std::make_shared<VectorProbes>();
  std::shared_ptr<KeptAnswers> answers_ = std::make_shared<KeptAnswers>();
};

}  // namespace sot::coshell
