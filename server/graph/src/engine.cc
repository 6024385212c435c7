#include <sot/graph/access_policy.hh>
#include <sot/graph/engine.hh>
#include <sot/graph/tick_profile.hh>
#include <sot/graph/value_text.hh>

#include <algorithm>
#include <cmath>

namespace sot::graph {
namespace {

// The `engine` entity: the clock, seen from scripts.
class EngineEntity final : public Entity {
 public:
  explicit EngineEntity(Engine& engine) : Entity("engine") {
    addCommand(
        "time", {}, "print the current tick",
        [&engine](const CommandArgs&) { return std::to_string(engine.time()) + "\n"; }, Effect::Reads);
    addCommand(
        "dt", {{"SECONDS", ArgKind::Number, true}}, "print, or set, the control period in seconds",
        [&engine](const CommandArgs& args) {
          if (args.has(0)) engine.setDt(args.number(0));
          return formatNumber(engine.dt()) + "\n";
        },
        Effect::ReadsWithoutArgs);
    addCommand("tick", {{"N", ArgKind::Integer, true}},
               "advance the clock N ticks (default 1); refused while a control loop owns the engine",
               [&engine](const CommandArgs& args) {
                 const long n = args.has(0) ? args.integer(0) : 1;
                 if (n < 0 || n > 100000000)
                   throw GraphError("engine.tick: N must be in [0, 1e8], got " + args.text(0));
                 if (engine.loopOwned()) throw GraphError("engine.tick: a control loop is ticking this engine");
                 for (long i = 0; i < n; ++i) engine.tick();
                 return std::string();
               });
    addCommand(
        "jobBudget", {{"MICROSECONDS", ArgKind::Integer, true}},
        "print, or set, how long a tick may spend on queued commands before leaving the rest to the next",
        [&engine](const CommandArgs& args) {
          if (args.has(0)) {
            const long us = args.integer(0);
            if (us < 0 || us > 1000000)
              throw GraphError("engine.jobBudget: expected 0 to 1000000 microseconds, got " + args.text(0));
            engine.setJobBudget(std::chrono::microseconds(us));
          }
          return std::to_string(engine.jobBudget().count()) + "\n";
        },
        Effect::ReadsWithoutArgs);
    addCommand(
        "profile", {{"on|off|reset", ArgKind::Text, true}},
        "print each entity's time per tick (self time: p50, p99, max, share), or start, stop or reset the profile",
        [&engine](const CommandArgs& args) {
          if (!args.has(0)) return engine.profile().table(engine.pool());
          const std::string& what = args.text(0);
          if (what == "on") {
            engine.profile().start(engine.pool());
          } else if (what == "off") {
            engine.profile().stop();
          } else if (what == "reset") {
            engine.profile().reset(engine.pool());
          } else {
            throw GraphError("engine.profile: expected on, off or reset, got '" + what + "'");
          }
          return std::string();
        },
        Effect::ReadsWithoutArgs);
    addCommand(
        "errors", {}, "print the number of tick errors and the last one",
        [&engine](const CommandArgs&) {
          return std::to_string(engine.tickErrors()) + (engine.tickErrors() ? ": " + engine.lastTickError() : "") +
                 "\n";
        },
        Effect::Reads);
  }
};

// Where relative paths are opened from; a deleted working directory allows a client nothing.
std::filesystem::path workingDirectory() {
  std::error_code error;
  std::filesystem::path directory = std::filesystem::current_path(error);
  return error ? std::filesystem::path("/nonexistent-working-directory") : directory;
}

}  // namespace

Engine::Engine()
    : accessPolicy_(std::make_unique<AccessPolicy>(AccessPolicy::clientDefaults(workingDirectory()))),
      evaluation_(std::make_unique<EvaluationContext>()),
      profile_(std::make_unique<TickProfile>()),
      pool_(std::make_unique<Pool>(*this)) {
  evaluation_->plans = true;
  pool_->add(std::make_unique<EngineEntity>(*this), "Engine");
}

Engine::~Engine() {
  {
    std::lock_guard lock(queueMutex_);
    for (Pending& p : queue_) p.result.set_exception(std::make_exception_ptr(GraphError("the engine was shut down")));
    queue_.clear();
  }
  pool_.reset();
}

void Engine::setDt(double dt) {
  static_assert(kMinDt == 1e-4 && kMaxDt == 1.0, "the message below names the bounds");
  if (!(dt >= kMinDt && dt <= kMaxDt)) {
    throw GraphError("dt must be in [0.0001, 1] seconds, got " + formatNumber(dt));
  }
  if (dt != dt_ && loopOwned()) {
    throw GraphError("dt is fixed at " + formatNumber(dt_) + " s while a control loop ticks this engine");
  }
  dt_ = dt;
}

void Engine::setAccessPolicy(AccessPolicy policy) {
  std::lock_guard graph(graphMutex_);
  *accessPolicy_ = std::move(policy);
}

void Engine::checkRead(const std::string& path, std::string_view command) const {
  if (caller_ != Caller::Local) accessPolicy_->checkRead(path, command);
}

void Engine::checkWrite(const std::string& path, std::string_view command) const {
  if (caller_ != Caller::Local) accessPolicy_->checkWrite(path, command);
}

void Engine::checkPluginPath(const std::string& path) const {
  if (caller_ != Caller::Local) accessPolicy_->checkPluginPath(path);
}

void Engine::checkMayChange(std::string_view what) const {
  if (caller_ != Caller::Observer) return;
  throw GraphError(std::string(what) +
                   ": an observer only reads (get, help, and the commands that change nothing); commands that change "
                   "the graph or the robot come from an operator (sot/coshell)");
}

void Engine::setJobBudget(std::chrono::microseconds budget) {
  if (budget.count() < 0) throw GraphError("the job budget cannot be negative");
  std::lock_guard graph(graphMutex_);
  jobBudget_ = budget;
}

std::size_t Engine::queuedJobs() const {
  std::lock_guard queue(queueMutex_);
  return queue_.size();
}

void Engine::tick() {
  std::lock_guard graph(graphMutex_);
  drainQueue(true);
  tickOnGraph();
}

void Engine::tickOnGraph() {
  const Time t = time_.load(std::memory_order_relaxed) + 1;
  time_.store(t, std::memory_order_release);
  TickProfile* profile = profile_->on() ? profile_.get() : nullptr;
  if (profile) {
    profile->beginTick();
    evaluation_->profile = profile;
  }
  for (Entity* e : ticking_) {
    if (profile) profile->enter(*e);
    try {
      e->onTick(t);
    } catch (const std::exception& error) {
      ++tickErrors_;
      lastTickError_ = e->name() + " at tick " + std::to_string(t) + ": " + error.what();
    } catch (...) {
      ++tickErrors_;
      lastTickError_ = e->name() + " at tick " + std::to_string(t) + ": an exception that is not a std::exception";
    }
    if (profile) profile->leave();
  }
  if (profile) {
    evaluation_->profile = nullptr;
    profile->endTick();
  }
}

void Engine::addTicking(Entity* entity) {
  ticking_.push_back(entity);
  std::stable_sort(ticking_.begin(), ticking_.end(),
                   [](const Entity* a, const Entity* b) { return a->tickPriority() < b->tickPriority(); });
}

void Engine::removeTicking(Entity* entity) {
  ticking_.erase(std::remove(ticking_.begin(), ticking_.end(), entity), ticking_.end());
}

std::future<std::string> Engine::post(Job job, std::size_t bytes) {
  std::list<Pending> item;
  item.push_back(Pending{std::move(job), {}, bytes});
  std::future<std::string> queued = item.back().result.get_future();
  std::unique_lock queue(queueMutex_);
  if (loopOwned_) {
    const std::size_t jobs = queue_.size() + drainingJobs_, queuedBytes = queuedBytes_ + drainingBytes_;
    if (jobs >= kMaxQueuedJobs || queuedBytes + bytes > kMaxQueuedBytes) {
      queue.unlock();
      throw GraphError("busy: " + std::to_string(jobs) + " jobs (" + std::to_string(queuedBytes) +
                       " bytes) wait for the control loop, at most " + std::to_string(kMaxQueuedJobs) + " jobs and " +
                       std::to_string(kMaxQueuedBytes) + " bytes; try again once they are applied");
    }
    // In the count before changes_: a tick that counts itself after this job sees it queued.
    queuedJobs_.fetch_add(1, std::memory_order_release);
    changes_.fetch_add(1, std::memory_order_acq_rel);
    structureChanges_.fetch_add(1, std::memory_order_acq_rel);
    queuedBytes_ += bytes;
    queue_.splice(queue_.end(), item);
    return queued;
  }
  changes_.fetch_add(1, std::memory_order_acq_rel);
  queue.unlock();
  Pending& now = item.back();
  std::lock_guard graph(graphMutex_);
  structureChanges_.fetch_add(1, std::memory_order_acq_rel);
  runJob(now);
  return queued;
}

std::string Engine::execute(Job job) { return post(std::move(job)).get(); }

void Engine::runPending() {
  std::lock_guard graph(graphMutex_);
  drainQueue(false);
}

void Engine::drainQueue(bool tickBegins) {
  // A job that ticks (engine.tick with no loop) must not drain the batch it belongs to.
  const bool drain = !drainingNow_;
  if (tickBegins) {
    // A job counted in changes_ before this tick was counted in queuedJobs_ before that, and is in
    // the queue once its poster lets go of the lock: so every job counted before the tick is
    // taken by it, and with none queued the tick takes no lock. A tick run by a job stamps
    // nothing: the rest of that job may change the graph after it, uncounted.
    const std::uint64_t changes = changes_.fetch_add(1, std::memory_order_acq_rel) + 1;
    tickChanges_ = runningJob_ ? 0 : changes;
  }
  if (!drain || queuedJobs_.load(std::memory_order_acquire) == 0) return;
  {
    std::lock_guard queue(queueMutex_);
    if (queue_.empty()) return;
    draining_.swap(queue_);
    queuedJobs_.store(0, std::memory_order_relaxed);
    // Still counted against the bound while they run: a client must not fill the queue again
    // behind the jobs the budget may leave for the next tick.
    drainingJobs_ = draining_.size();
    drainingBytes_ = queuedBytes_;
    queuedBytes_ = 0;
  }
  drainingNow_ = true;
  const auto started = std::chrono::steady_clock::now();
  auto next = draining_.begin();
  do {
    runJob(*next++);
  } while (next != draining_.end() && std::chrono::steady_clock::now() - started < jobBudget_);
  std::size_t leftBytes = 0;
  for (auto it = next; it != draining_.end(); ++it) leftBytes += it->bytes;
  {
    std::lock_guard queue(queueMutex_);
    if (next != draining_.end()) {
      // Ahead of what was posted meanwhile: the jobs keep the order they were posted in.
      const auto left = static_cast<std::size_t>(std::distance(next, draining_.end()));
      queue_.splice(queue_.begin(), draining_, next, draining_.end());
      queuedJobs_.fetch_add(left, std::memory_order_relaxed);
      queuedBytes_ += leftBytes;
      // Values copied at the end of this tick do not show the jobs still waiting.
      if (tickBegins) tickChanges_ = 0;
    }
    drainingJobs_ = 0;
    drainingBytes_ = 0;
  }
  draining_.clear();
  drainingNow_ = false;
}

void Engine::runJob(Pending& pending) {
  const bool outer = !runningJob_;
  runningJob_ = true;
  try {
    pending.result.set_value(pending.job());
  } catch (...) {
    pending.result.set_exception(std::current_exception());
  }
  if (outer) runningJob_ = false;
}

bool Engine::loopOwned() const {
  std::lock_guard queue(queueMutex_);
  return loopOwned_;
}

Engine::LoopOwnership::LoopOwnership(Engine& engine) : engine_(engine) {
  std::lock_guard queue(engine_.queueMutex_);
  if (engine_.loopOwned_) throw GraphError("the engine is already ticked by another loop");
  engine_.loopOwned_ = true;
}

Engine::LoopOwnership::~LoopOwnership() {
  {
    std::lock_guard queue(engine_.queueMutex_);
    engine_.loopOwned_ = false;
    engine_.structureChanges_.fetch_add(1, std::memory_order_acq_rel);
  }
  // Every job still queued, whatever the budget: their posters wait for them. No more come:
  // from now on a job runs at once.
  while (engine_.queuedJobs() > 0) engine_.runPending();
}

}  // namespace sot::graph
