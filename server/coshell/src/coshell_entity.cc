#include <sot/coshell/coshell_entity.hh>
#include <sot/graph/access_policy.hh>
#include <sot/graph/engine.hh>
#include <sot/graph/pool.hh>

#include <memory>

namespace sot::coshell {

bool VectorProbes::read(const std::string& path, const graph::Engine& engine, graph::Vector& out) {
  std::lock_guard lock(mutex_);
  for (Probe& probe : probes_) {
    if (probe.path != path) continue;
    probe.lastRead = engine.time();
    // Read under the lock, after the copy: a job posted or a tick begun since makes it stale.
    if (probe.copiedAt == 0 || probe.copiedAt != engine.changes()) {
      ++probe.missed;
      return false;
    }
    out = probe.value;
    ++probe.answered;
    return true;
  }
  return false;
}

std::shared_ptr<const std::string> KeptAnswers::find(const std::string& text, std::uint64_t structureChanges) {
  std::lock_guard lock(mutex_);
  if (keptAt_ != structureChanges) return nullptr;
  const auto kept = answers_.find(text);
  if (kept == answers_.end()) return nullptr;
  ++answered_;
  return kept->second;
}

void KeptAnswers::carryTo(std::uint64_t at) {
  std::unique_lock lock(mutex_, std::try_to_lock);
  if (lock && keptAt_ + 1 == at) keptAt_ = at;
}

void KeptAnswers::keep(const std::string& text, std::string answer, std::uint64_t at) {
  std::unique_lock lock(mutex_, std::try_to_lock);
  if (!lock) return;
  if (keptAt_ + 1 == at) {
    keptAt_ = at;
  } else if (keptAt_ != at) {
    answers_.clear();
    bytes_ = 0;
    keptAt_ = at;
  }
  const std::size_t bytes = text.size() + answer.size();
  if (answers_.size() == kMaxAnswers || bytes_ + bytes > kMaxBytes) return;
  if (answers_.try_emplace(text, std::make_shared<const std::string>(std::move(answer))).second) {
    bytes_ += bytes;
    ++kept_;
  }
}

CoshellEntity::CoshellEntity(std::string name) : graph::Entity(std::move(name)) {
  addCommand(
      "probes", {}, "list the signals readVector answers from a copy taken each tick",
      [this](const graph::CommandArgs&) {
        std::lock_guard lock(probes_->mutex_);
        std::string text;
        for (const VectorProbes::Probe& probe : probes_->probes_) {
          text += probe.path + " (" + probe.input->name() + "): " + std::to_string(probe.answered) +
                  " reads answered from the copy, " + std::to_string(probe.missed) + " through the loop" +
                  (probe.copiedAt == 0 ? "; not copied now" : "") + "\n";
        }
        return text.empty() ? std::string("no probes: readVector has not been called\n") : text;
      },
      graph::Effect::Reads);
  addCommand(
      "answers", {}, "count the runAndRead calls answered from an answer kept since the last command",
      [this](const graph::CommandArgs&) {
        std::lock_guard lock(answers_->mutex_);
        return std::to_string(answers_->answered_) + " calls answered from a kept answer, " +
               std::to_string(answers_->kept_) + " answers kept after going through the loop\n";
      },
      graph::Effect::Reads);
  addCommand(
      "policy", {}, "what clients may read, write and load, and what this caller is",
      [this](const graph::CommandArgs&) {
        const graph::Caller caller = engine().caller();
        return engine().accessPolicy().describe() + "this caller: " +
               (caller == graph::Caller::Observer   ? "an observer (reads only)"
                : caller == graph::Caller::Operator ? "an operator (bound by the policy)"
                                                    : "the process itself (not bound by the policy)") +
               "\n";
      },
      graph::Effect::Reads);
}

CoshellEntity::~CoshellEntity() {
  // The inputs go with this entity; a servant that keeps the table finds no probe in it.
  std::lock_guard lock(probes_->mutex_);
  probes_->probes_.clear();
}

void CoshellEntity::onTick(graph::Time t) {
  std::unique_lock lock(probes_->mutex_, std::try_to_lock);
  if (!lock) return;
  const std::uint64_t copiedAt = inPool() ? engine().tickChanges() : 0;
  for (VectorProbes::Probe& probe : probes_->probes_) {
    probe.copiedAt = 0;
    if (t - probe.lastRead > VectorProbes::kIdleTicks || probe.input->source() != probe.source) continue;
    try {
      const graph::Vector& value = (*probe.input)(t);
      if (value.size() != probe.value.size()) continue;  // resized by the next read, off the tick
      probe.value = value;
      probe.copiedAt = copiedAt;
    } catch (const std::exception&) {
      // The read through the loop will say what is wrong.
    }
  }
}

void CoshellEntity::watch(graph::TypedSignal<graph::Vector>& signal) {
  std::unique_lock lock(probes_->mutex_, std::try_to_lock);
  if (!lock) return;
  const graph::Time now = inPool() ? engine().time() : 0;
  const std::string path = signal.path();
  for (VectorProbes::Probe& probe : probes_->probes_) {
    if (probe.path != path) continue;
    probe.source = &signal;
    if (probe.input->source() != &signal) {  // the entity was made again, or a script re-plugged the probe
      try {
        probe.input->plug(signal);
      } catch (const graph::GraphError&) {
        // A script made `signal` read the probe: plugging it back would close a cycle. The read
        // that called this stands; the probe is not copied (its source is not `signal`).
        return;
      }
    }
    probe.value = signal.get(now);
    probe.lastRead = now;
    return;
  }
  if (probes_->probes_.size() == VectorProbes::kMaxProbes) return;
  std::string name;
  for (std::size_t n = probes_->probes_.size(); name.empty() || findSignal(name); ++n)
    name = "probe" + std::to_string(n);
  graph::Input<graph::Vector>& input = addDynamicSignal(std::make_unique<graph::Input<graph::Vector>>(
      this, name, "copied at the end of each tick for readVector of " + path));
  input.plug(signal);
  probes_->probes_.push_back(VectorProbes::Probe{path, &input, &signal, signal.get(now), 0, now, 0, 1});
}

int CoshellEntity::createOutputVectorSignal(const std::string& name) {
  if (!graph::isValidEntityName(name))
    throw graph::GraphError("createOutputVectorSignal: '" + name +
                            "' is not a signal name (a letter or '_', then letters, digits, '_' or '-')");
  for (std::size_t i = 0; i < outputs_.size(); ++i) {
    if (outputs_[i].signal->name() == name) return static_cast<int>(i);
  }
  if (findSignal(name))
    throw graph::GraphError("createOutputVectorSignal: " + this->name() + "." + name + " already exists as an input");
  const std::size_t rank = outputs_.size();
  auto signal = std::make_unique<graph::Output<graph::Vector>>(
      this, name, "written by a coshell client (writeOutputVectorSignal rank " + std::to_string(rank) + ")");
  signal->computeWith([this, rank](graph::Vector& v, graph::Time) {
    const WrittenOutput& slot = outputs_[rank];
    if (!slot.written)
      throw graph::GraphError(slot.signal->path() + ": no client wrote it yet (writeOutputVectorSignal " +
                              std::to_string(rank) + ")");
    v = slot.value;
  });
  outputs_.push_back(WrittenOutput{&addDynamicSignal(std::move(signal)), graph::Vector(), false});
  return static_cast<int>(rank);
}

int CoshellEntity::createInputVectorSignal(const std::string& name) {
  if (!graph::isValidEntityName(name))
    throw graph::GraphError("createInputVectorSignal: '" + name +
                            "' is not a signal name (a letter or '_', then letters, digits, '_' or '-')");
  for (std::size_t i = 0; i < inputs_.size(); ++i) {
    if (inputs_[i]->name() == name) return static_cast<int>(i);
  }
  if (findSignal(name))
    throw graph::GraphError("createInputVectorSignal: " + this->name() + "." + name + " already exists as an output");
  const std::size_t rank = inputs_.size();
  auto signal = std::make_unique<graph::Input<graph::Vector>>(
      this, name, "read by a coshell client (readInputVectorSignal rank " + std::to_string(rank) + ")");
  inputs_.push_back(&addDynamicSignal(std::move(signal)));
  return static_cast<int>(rank);
}

void CoshellEntity::checkRank(int rank, std::size_t count, const char* what) const {
  if (rank < 0 || static_cast<std::size_t>(rank) >= count) {
    throw graph::GraphError(std::string(what) + ": no signal of rank " + std::to_string(rank) + " on " + name() + " (" +
                            std::to_string(count) + " created)");
  }
}

void CoshellEntity::writeOutputVectorSignal(int rank, const graph::Vector& value) {
  checkRank(rank, outputs_.size(), "writeOutputVectorSignal");
  WrittenOutput& slot = outputs_[static_cast<std::size_t>(rank)];
  slot.value = value;
  slot.written = true;
  slot.signal->invalidate();
}

const graph::Vector& CoshellEntity::readInputVectorSignal(int rank, graph::Time t) {
  checkRank(rank, inputs_.size(), "readInputVectorSignal");
  return (*inputs_[static_cast<std::size_t>(rank)])(t);
}

}  // namespace sot::coshell
