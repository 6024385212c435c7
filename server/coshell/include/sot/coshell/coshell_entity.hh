// The `coshell` entity: the vector signals that CORBA clients create, write and read.
//
//   createOutputVectorSignal NAME → coshell.NAME, an output the graph plugs from, written by clients
//   createInputVectorSignal NAME  → coshell.NAME, an input the graph plugs into, read by clients
//
// Ranks count outputs and inputs separately, from 0, in order of creation.
#pragma once

#include <sot/graph/entity.hh>

#include <string>
#include <vector>

namespace sot::coshell {

class CoshellEntity final : public Entity {
 public:
  explicit CoshellEntity(std::string name = "coshell");

  // The rank of the new signal, or of the existing one when NAME is already an output (an input).
  // Throws GraphError when NAME is not an identifier or is a signal of the other direction.
  int createOutputVectorSignal(const std::string& name);
  int createInputVectorSignal(const std::string& name);

  // Throws GraphError on a rank that was never returned.
  void writeOutputVectorSignal(int rank, const Vector& value);
  const Vector& readInputVectorSignal(int rank, Time t);

 private:
  struct WrittenOutput {
    Output<Vector>* signal = nullptr;
    Vector value;
    bool written = false;
  };
  void checkRank(int rank, std::size_t count, const char* what) const;

  std::vector<WrittenOutput> outputs_;
  std::vector<Input<Vector>*> inputs_;
};

}  // namespace sot::coshell
