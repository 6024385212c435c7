// The bare reference: SOT_Server_Command answered at once in the CORBA thread, with no engine.
#pragma once

#include "SOT_Server_Command.hh"

#include <algorithm>

namespace sot::bench {

class EchoServant final : public POA_CorbaServer::SOT_Server_Command {
 public:
  using CharSeq = CorbaServer::SOT_Server_Command::CharSeq;
  using DoubleSeq = CorbaServer::SOT_Server_Command::DoubleSeq;

  EchoServant() : vector_(36) {
    vector_.length(36);
    for (CORBA::ULong i = 0; i < 36; ++i) vector_[i] = 0.5 * i;
  }
  void run(const CharSeq&) override {}
  // Sends the command back: a reply of the same size as the coshell's to a short command.
  void runAndRead(const CharSeq& cmd, CorbaServer::SOT_Server_Command::StringStreamer_out os) override {
    auto* output = new CorbaServer::SOT_Server_Command::StringStreamer(cmd.length());
    output->length(cmd.length());
    std::copy(cmd.get_buffer(), cmd.get_buffer() + cmd.length(), output->get_buffer());
    os = output;
  }
  void readVector(const CharSeq&, CorbaServer::SOT_Server_Command::DoubleSeq_out value) override {
    value = new DoubleSeq(vector_);
  }
  CORBA::Long createOutputVectorSignal(const CharSeq&) override { return 0; }
  CORBA::Long createInputVectorSignal(const CharSeq&) override { return 0; }
  void readInputVectorSignal(CORBA::Long, CorbaServer::SOT_Server_Command::DoubleSeq_out value) override {
    value = new DoubleSeq(vector_);
  }
  void writeOutputVectorSignal(CORBA::Long, const DoubleSeq&) override {}

 private:
  DoubleSeq vector_;
};

}  // namespace sot::bench
