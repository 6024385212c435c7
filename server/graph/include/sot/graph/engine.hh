// Engine: one graph (pool, plugins), its clock, and the queue through which other threads
// change it. Commands are applied between two ticks, never during one.
#pragma once

#include <sot/graph/plugin_loader.hh>
#include <sot/graph/pool.hh>

#include <atomic>
#include <chrono>
#include <list>
#include <functional>
#include <future>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

namespace sot::graph {

class AccessPolicy;
class TickProfile;

// Whom the graph runs a command for. The process's own scripts (its command line, an init
// script, sot-shell) may do anything; a coshell client is bound by the engine's access policy,
// and an observer client also runs only commands that change nothing.
enum class Caller { Local, Operator, Observer };

class Engine {
 public:
  using Job = std::function<std::string()>;

  Engine();
  ~Engine();
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  Pool& pool() { return *pool_; }
  PluginLoader& plugins() { return plugins_; }

  Time time() const { return time_.load(std::memory_order_acquire); }
  double dt() const { return dt_; }
  // In [kMinDt, kMaxDt] seconds. Fixed while a loop owns the engine: the loop's real period is
  // what it is, and integrating with another dt would move the robot faster than its limits.
  // Setting the value it already has is accepted.
  void setDt(double dt);
  static constexpr double kMinDt = 1e-4;
  static constexpr double kMaxDt = 1.0;

  // One control period: applies queued commands, advances the clock, then lets every ticking
  // entity act (in tickPriority order). Errors of entities are counted, never thrown.
  void tick();
  std::uint64_t tickErrors() const { return tickErrors_; }
  // Per-entity timing of the ticks (`engine.profile`); off until started.
  TickProfile& profile() { return *profile_; }
  const std::string& lastTickError() const { return lastTickError_; }

  // Runs `job` on the graph: between two ticks when a loop owns the engine, at once (serialised
  // with other posters) when none does. The future carries the result or the job's exception.
  // The loop's queue is bounded: past kMaxQueuedJobs jobs, or kMaxQueuedBytes of the `bytes`
  // the posters declare (the command text they carry), post throws GraphError "busy: ...".
  std::future<std::string> post(Job job, std::size_t bytes = 0);
  static constexpr std::size_t kMaxQueuedJobs = 1024;
  static constexpr std::size_t kMaxQueuedBytes = std::size_t{64} << 20;
  std::size_t queuedJobs() const;
  // How long one tick (or one idle pass of a loop) may spend on queued jobs: once it is spent,
  // the jobs left wait for the next tick, in order. Each job runs whole, and at least one runs
  // per pass, so a long job delays its tick but cannot starve the queue. Default 1 ms.
  void setJobBudget(std::chrono::microseconds budget);
  std::chrono::microseconds jobBudget() const { return jobBudget_; }
  // Convenience: post and wait.
  std::string execute(Job job);

  // The policy for operator and observer clients (AccessPolicy::clientDefaults of the working
  // directory until set). Set it before clients are served.
  const AccessPolicy& accessPolicy() const { return *accessPolicy_; }
  void setAccessPolicy(AccessPolicy policy);
  // Whom the command being run is for (graph thread only); Local outside any CallerScope.
  Caller caller() const { return caller_; }
  class CallerScope {
   public:
    CallerScope(Engine& engine, Caller caller) : engine_(engine), previous_(engine.caller_) { engine.caller_ = caller; }
    ~CallerScope() { engine_.caller_ = previous_; }
    CallerScope(const CallerScope&) = delete;
    CallerScope& operator=(const CallerScope&) = delete;

   private:
    Engine& engine_;
    Caller previous_;
  };
  // What a command may touch, for the caller of the moment: each throws GraphError when the
  // policy forbids it, and does nothing for a Local caller.
  void checkRead(const std::string& path, std::string_view command) const;
  void checkWrite(const std::string& path, std::string_view command) const;
  void checkPluginPath(const std::string& path) const;
  // Throws for an observer: `what` changes the graph or the robot.
  void checkMayChange(std::string_view what) const;

  // Held by the thread that ticks in a loop; while it lives, posted jobs wait for the next tick.
  class LoopOwnership {
   public:
    explicit LoopOwnership(Engine& engine);
    ~LoopOwnership();
    LoopOwnership(const LoopOwnership&) = delete;
    LoopOwnership& operator=(const LoopOwnership&) = delete;

   private:
    Engine& engine_;
  };
  bool loopOwned() const;

  // Runs what is queued now (called by tick; a loop may call it while idle).
  void runPending();

  // Counts what can change a signal's value between two reads: every job posted, every tick.
  // A copy of a value taken at the end of a tick is current while changes() still equals that
  // tick's tickChanges() (so readVector can answer from a copy without waiting for the loop).
  std::uint64_t changes() const { return changes_.load(std::memory_order_acquire); }
  // changes() as the running tick began, after taking the queued jobs; 0 for a tick run by a job
  // (ticking thread only).
  std::uint64_t tickChanges() const { return tickChanges_; }
  // Counts what may change the graph's structure (entities, signals, plugs, what commands set):
  // every job posted, and every time a loop lets go of the engine (from then on scripts may change
  // the graph directly). Ticks are not counted: what a command tagged Effect::Describes printed
  // stays true while this keeps its value. A job run at once is counted as it begins, so that
  // every job counted before it has run.
  std::uint64_t structureChanges() const { return structureChanges_.load(std::memory_order_acquire); }

 private:
  friend class Pool;
  struct Pending {
    Job job;
    std::promise<std::string> result;
    std::size_t bytes = 0;
  };
  void tickOnGraph();
  // Runs a job, its result or exception into its promise (graphMutex_ held).
  void runJob(Pending& pending);
  // Runs the queued jobs (graphMutex_ held); `tickBegins`: first counts the tick in changes_ (every
  // job counted before it is then taken).
  void drainQueue(bool tickBegins);
  void addTicking(Entity* entity);
  void removeTicking(Entity* entity);

  std::unique_ptr<AccessPolicy> accessPolicy_;
  Caller caller_ = Caller::Local;
  PluginLoader plugins_;                           // declared first: destroyed after the entities of its classes
  std::unique_ptr<EvaluationContext> evaluation_;  // of the entities of pool_
  std::unique_ptr<TickProfile> profile_;           // before pool_: the pool tells it of each entity added
  std::unique_ptr<Pool> pool_;
  std::atomic<Time> time_{0};
  double dt_ = 0.005;
  std::vector<Entity*> ticking_;
  std::uint64_t tickErrors_ = 0;
  std::string lastTickError_;

  std::recursive_mutex graphMutex_;  // held while the graph is being changed or ticked
  mutable std::mutex queueMutex_;
  // Lists, so that a job is allocated outside the lock and spliced in: a client preempted while
  // posting never holds the lock the loop takes.
  std::list<Pending> queue_;
  std::list<Pending> draining_;
  std::size_t queuedBytes_ = 0;  // of queue_, under queueMutex_
  // Of draining_ while it runs, under queueMutex_: counted against the queue's bound.
  std::size_t drainingJobs_ = 0;
  std::size_t drainingBytes_ = 0;
  std::chrono::microseconds jobBudget_{1000};
  bool drainingNow_ = false;
  bool loopOwned_ = false;
  std::atomic<std::size_t> queuedJobs_{0};  // queue_.size(), changed under queueMutex_, read by a tick without it
  std::atomic<std::uint64_t> changes_{0};   // changed under queueMutex_ by posts, and by each tick
  std::uint64_t tickChanges_ = 0;
  std::atomic<std::uint64_t> structureChanges_{0};  // changed under queueMutex_ or graphMutex_
  bool runningJob_ = false;                         // graphMutex_ held
};

}  // namespace sot::graph
