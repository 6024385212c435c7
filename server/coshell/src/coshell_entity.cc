#include <sot/coshell/coshell_entity.hh>
#include <sot/graph/pool.hh>

#include <memory>

namespace sot::coshell {

CoshellEntity::CoshellEntity(std::string name) : Entity(std::move(name)) {}

int CoshellEntity::createOutputVectorSignal(const std::string& name) {
  if (!isValidEntityName(name)) throw GraphError("createOutputVectorSignal: '" + name + "' is not a signal name (a letter or '_', then letters, digits, '_' or '-')");
  for (std::size_t i = 0; i < outputs_.size(); ++i) {
    if (outputs_[i].signal->name() == name) return static_cast<int>(i);
  }
  if (findSignal(name)) throw GraphError("createOutputVectorSignal: " + this->name() + "." + name + " already exists as an input");
  const std::size_t rank = outputs_.size();
  auto signal = std::make_unique<Output<Vector>>(this, name, "written by a coshell client (writeOutputVectorSignal rank " + std::to_string(rank) + ")");
  signal->computeWith([this, rank](Vector& v, Time) {
    const WrittenOutput& slot = outputs_[rank];
    if (!slot.written) throw GraphError(slot.signal->path() + ": no client wrote it yet (writeOutputVectorSignal " + std::to_string(rank) + ")");
    v = slot.value;
  });
  outputs_.push_back(WrittenOutput{&addDynamicSignal(std::move(signal)), Vector(), false});
  return static_cast<int>(rank);
}

int CoshellEntity::createInputVectorSignal(const std::string& name) {
  if (!isValidEntityName(name)) throw GraphError("createInputVectorSignal: '" + name + "' is not a signal name (a letter or '_', then letters, digits, '_' or '-')");
  for (std::size_t i = 0; i < inputs_.size(); ++i) {
    if (inputs_[i]->name() == name) return static_cast<int>(i);
  }
  if (findSignal(name)) throw GraphError("createInputVectorSignal: " + this->name() + "." + name + " already exists as an output");
  const std::size_t rank = inputs_.size();
  auto signal = std::make_unique<Input<Vector>>(this, name, "read by a coshell client (readInputVectorSignal rank " + std::to_string(rank) + ")");
  inputs_.push_back(&addDynamicSignal(std::move(signal)));
  return static_cast<int>(rank);
}

void CoshellEntity::checkRank(int rank, std::size_t count, const char* what) const {
  if (rank < 0 || static_cast<std::size_t>(rank) >= count) {
    throw GraphError(std::string(what) + ": no signal of rank " + std::to_string(rank) + " on " + name() + " (" + std::to_string(count) + " created)");
  }
}

void CoshellEntity::writeOutputVectorSignal(int rank, const Vector& value) {
  checkRank(rank, outputs_.size(), "writeOutputVectorSignal");
  WrittenOutput& slot = outputs_[static_cast<std::size_t>(rank)];
  slot.value = value;
  slot.written = true;
  slot.signal->invalidate();
}

const Vector& CoshellEntity::readInputVectorSignal(int rank, Time t) {
  checkRank(rank, inputs_.size(), "readInputVectorSignal");
  return (*inputs_[static_cast<std::size_t>(rank)])(t);
}

}  // namespace sot::coshell
