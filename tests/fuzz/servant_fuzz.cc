// Bytes decoded into calls of the coshell servant (the format is in servant_fuzz.hh), made in
// process on an engine that no loop owns, so that each job runs as it is posted. Must hold: only
// what a CORBA client may receive escapes (CommandFailed, and from run only system exceptions); a
// name keeps its rank and a new one takes the next; a rank never returned is refused; readVector
// answers exactly when the signal can be read, with its value bit for bit (a probe's copy is never
// stale), and an output just written reads back; after the input the engine still ticks, the
// coshell entity is still in the pool, and runAndRead answers `engine.time` with the engine's time.
#include "servant_fuzz.hh"
#include "script_guard.hh"

#include "command_servant.hh"

#include <sot/coshell/coshell_entity.hh>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace {

using sot::coshell::CommandServant;
using sot::fuzz::ServantOperation;

constexpr const char* kEntityName = "coshell";
constexpr std::string_view kPrelude =
    "new AllTypes all\nnew VectorSum sum\nnew VectorSource src\n"
    "set src.value [2](1,2)\nplug src.out sum.a\nplug src.out sum.b\n";
constexpr std::size_t kServantMaxNameBytes = 1024;  // command_servant.cc refuses longer names
constexpr std::size_t kStretchedTextBytes = 4096;
constexpr std::size_t kStretchedVectorValues = 1024;

[[noreturn]] void broken(const std::string& what) {
  std::fprintf(stderr, "invariant broken: %s\n", what.c_str());
  std::abort();
}

// `items` repeated up to `length` (`filler` when there are none), doubling what is filled.
template <class Sequence>
Sequence repeated(const Sequence& items, std::size_t length, typename Sequence::value_type filler) {
  Sequence out(length, filler);
  if (items.empty()) return out;
  std::size_t filled = std::min(items.size(), length);
  std::copy_n(items.begin(), filled, out.begin());
  while (filled < length) {
    const std::size_t more = std::min(filled, length - filled);
    std::copy_n(out.begin(), more, out.begin() + static_cast<std::ptrdiff_t>(filled));
    filled += more;
  }
  return out;
}

class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}
  bool empty() const { return bytes_.empty(); }

  std::uint8_t byte() {
    if (bytes_.empty()) return 0;
    const std::uint8_t b = bytes_.front();
    bytes_ = bytes_.subspan(1);
    return b;
  }

  // `stretch`: 0, or the factor of the call's stretch byte.
  std::string text(std::size_t stretch) {
    const std::span<const std::uint8_t> bytes = take(u16());
    std::string text(bytes.begin(), bytes.end());
    return stretch ? repeated(text, stretch * kStretchedTextBytes, 'x') : text;
  }

  CORBA::Long rank() {
    const auto small = static_cast<std::int8_t>(byte());
    if (small != std::numeric_limits<std::int8_t>::min()) return small;
    std::uint32_t bits = 0;
    for (int shift = 0; shift < 32; shift += 8) bits |= std::uint32_t{byte()} << shift;
    return static_cast<CORBA::Long>(bits);
  }

  CommandServant::DoubleSeq doubles(std::size_t stretch) {
    const std::span<const std::uint8_t> bytes = take(std::size_t{u16()} * sizeof(double));
    std::vector<double> values(bytes.size() / sizeof(double));
    if (!values.empty()) std::memcpy(values.data(), bytes.data(), values.size() * sizeof(double));
    if (stretch) values = repeated(values, stretch * kStretchedVectorValues, std::numeric_limits<double>::quiet_NaN());
    CommandServant::DoubleSeq seq(static_cast<CORBA::ULong>(values.size()));
    seq.length(static_cast<CORBA::ULong>(values.size()));
    std::copy(values.begin(), values.end(), seq.get_buffer());
    return seq;
  }

 private:
  std::uint16_t u16() {
    const std::uint16_t low = byte();
    return static_cast<std::uint16_t>(low | byte() << 8);
  }
  // A length that claims more than is left takes what is left.
  std::span<const std::uint8_t> take(std::size_t n) {
    const std::span<const std::uint8_t> taken = bytes_.first(std::min(n, bytes_.size()));
    bytes_ = bytes_.subspan(taken.size());
    return taken;
  }

  std::span<const std::uint8_t> bytes_;
};

sot::graph::Vector toVector(const CommandServant::DoubleSeq& values) {
  return Eigen::Map<const sot::graph::Vector>(values.get_buffer(), static_cast<Eigen::Index>(values.length()));
}

// Bit for bit: a NaN equals the same NaN.
bool sameBits(const sot::graph::Vector& a, const sot::graph::Vector& b) {
  return a.size() == b.size() &&
         (a.size() == 0 || std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0);
}

CommandServant::CharSeq charSeq(const std::string& text) {
  CommandServant::CharSeq chars(static_cast<CORBA::ULong>(text.size()));
  chars.length(static_cast<CORBA::ULong>(text.size()));
  if (!text.empty()) std::memcpy(chars.get_buffer(), text.data(), text.size());
  return chars;
}

// The signals of one direction as the servant answered: name by rank.
class ClientSignals {
 public:
  explicit ClientSignals(const char* operation) : operation_(operation) {}

  void answered(const std::string& name, CORBA::Long rank) {
    const auto found = std::find(names_.begin(), names_.end(), name);
    const auto expected = static_cast<CORBA::Long>(found - names_.begin());
    if (rank != expected) {
      broken(std::string(operation_) + " '" + name + "': rank " + std::to_string(rank) + ", expected " +
             std::to_string(expected));
    }
    if (found == names_.end()) names_.push_back(name);
  }
  void requireKnown(CORBA::Long rank, const char* accepting) const {
    if (!known(rank)) broken(std::string(accepting) + " accepted rank " + std::to_string(rank) + ", never returned");
  }
  const std::string& name(CORBA::Long rank) const { return names_[static_cast<std::size_t>(rank)]; }

 private:
  bool known(CORBA::Long rank) const { return rank >= 0 && static_cast<std::size_t>(rank) < names_.size(); }

  const char* operation_;
  std::vector<std::string> names_;
};

class Session {
 public:
  Session() : interpreter_(engine_), servant_(engine_, interpreter_, {}, kEntityName) {
    interpreter_.runText(kPrelude, "prelude");
    engine_.pool().add(std::make_unique<sot::coshell::CoshellEntity>(kEntityName), "Coshell");
    engine_.pool().pin(kEntityName, "the fuzzed servant");
  }

  void callNext(Reader& in) {
    const std::uint8_t op = in.byte();
    const auto operation = static_cast<ServantOperation>(op % sot::fuzz::kServantOperations);
    try {
      call(operation, op >= sot::fuzz::kFirstStretched ? in.byte() + 1u : 0, in);
    } catch (const CorbaServer::CommandFailed& failed) {
      if (operation == ServantOperation::Run)
        broken(std::string("run raised CommandFailed, which its IDL does not declare: ") + failed.message.in());
    } catch (const CORBA::SystemException&) {
    } catch (const std::exception& error) {
      broken(std::string("not a CORBA exception: ") + error.what());
    } catch (...) {
      broken("an exception that is neither CommandFailed nor a CORBA system exception");
    }
  }

  void checkStillServing() {
    if (!dynamic_cast<sot::coshell::CoshellEntity*>(engine_.pool().find(kEntityName)))
      broken("the coshell entity left the pool");
    const sot::graph::Time before = engine_.time();
    const std::uint64_t errors = engine_.tickErrors();
    engine_.tick();
    if (engine_.time() != before + 1)
      broken("a tick took the engine from " + std::to_string(before) + " to " + std::to_string(engine_.time()));
    if (engine_.tickErrors() != errors) broken("a tick failed: " + engine_.lastTickError());
    std::string answer;
    try {
      CorbaServer::SOT_Server_Command::StringStreamer_var output;
      servant_.runAndRead(charSeq("engine.time"), output.out());
      answer.assign(reinterpret_cast<const char*>(output->get_buffer()), output->length());
    } catch (const CorbaServer::CommandFailed& failed) {
      broken(std::string("runAndRead engine.time failed: ") + failed.message.in());
    }
    if (answer != std::to_string(engine_.time()) + "\n")
      broken("runAndRead engine.time answered '" + answer + "' at tick " + std::to_string(engine_.time()));
  }

 private:
  void call(ServantOperation operation, std::size_t stretch, Reader& in) {
    switch (operation) {
      case ServantOperation::Run: {
        const std::string text = in.text(stretch);
        if (!sot::fuzz::reachesOutside(text)) servant_.run(charSeq(text));
        return;
      }
      case ServantOperation::RunAndRead: {
        const std::string text = in.text(stretch);
        if (sot::fuzz::reachesOutside(text)) return;
        CorbaServer::SOT_Server_Command::StringStreamer_var output;
        servant_.runAndRead(charSeq(text), output.out());
        return;
      }
      case ServantOperation::ReadVector: readVectorChecked(in.text(stretch)); return;
      case ServantOperation::CreateOutputVectorSignal: {
        const std::string name = in.text(stretch);
        outputs_.answered(name, servant_.createOutputVectorSignal(charSeq(name)));
        return;
      }
      case ServantOperation::CreateInputVectorSignal: {
        const std::string name = in.text(stretch);
        inputs_.answered(name, servant_.createInputVectorSignal(charSeq(name)));
        return;
      }
      case ServantOperation::ReadInputVectorSignal: {
        const CORBA::Long rank = in.rank();
        CommandServant::DoubleSeq_var value;
        servant_.readInputVectorSignal(rank, value.out());
        inputs_.requireKnown(rank, "readInputVectorSignal");
        return;
      }
      case ServantOperation::WriteOutputVectorSignal: {
        const CORBA::Long rank = in.rank();
        const CommandServant::DoubleSeq values = in.doubles(stretch);
        servant_.writeOutputVectorSignal(rank, values);
        outputs_.requireKnown(rank, "writeOutputVectorSignal");
        checkReadsBack(std::string(kEntityName) + "." + outputs_.name(rank), values);
        return;
      }
      case ServantOperation::Tick: engine_.tick(); return;
    }
  }

  // The value of `path` read on this thread, as the graph has it now; nullopt when it cannot be read.
  std::optional<sot::graph::Vector> readDirectly(const std::string& path) {
    try {
      sot::graph::SignalBase& signal = engine_.pool().signal(path);
      if (signal.type() != sot::graph::SignalType::Vector) return std::nullopt;
      return static_cast<sot::graph::TypedSignal<sot::graph::Vector>&>(signal).get(engine_.time());
    } catch (const std::exception&) {
      return std::nullopt;
    }
  }

  // readVector, which must answer (from its probe's copy or through the graph) exactly when the
  // signal can be read, with its value; nullopt when it failed.
  std::optional<sot::graph::Vector> readVectorChecked(const std::string& path) {
    CommandServant::DoubleSeq_var answer;
    std::optional<std::string> failure;
    try {
      servant_.readVector(charSeq(path), answer.out());
    } catch (const CorbaServer::CommandFailed& failed) {
      failure = failed.message.in();
    }
    if (path.size() > kServantMaxNameBytes) {
      if (!failure) broken("readVector accepted a name of " + std::to_string(path.size()) + " bytes");
      return std::nullopt;
    }
    const std::optional<sot::graph::Vector> expected = readDirectly(path);
    if (failure) {
      if (expected)
        broken("readVector " + path + " failed (" + *failure + "), and the signal reads " +
               std::to_string(expected->size()) + " values");
      return std::nullopt;
    }
    if (!expected) broken("readVector " + path + " answered, and the signal cannot be read");
    const sot::graph::Vector answered = toVector(answer.in());
    if (!sameBits(answered, *expected))
      broken("readVector " + path + " answered " + std::to_string(answered.size()) + " values, not the signal's " +
             std::to_string(expected->size()));
    return answered;
  }

  void checkReadsBack(const std::string& path, const CommandServant::DoubleSeq& written) {
    const std::optional<sot::graph::Vector> read = readVectorChecked(path);
    if (!read) broken(path + " was just written, and readVector fails");
    if (!sameBits(*read, toVector(written)))
      broken(path + " was written " + std::to_string(written.length()) + " values, readVector answers " +
             std::to_string(read->size()) + " that differ");
  }

  sot::graph::Engine engine_;
  sot::script::Interpreter interpreter_;
  CommandServant servant_;
  ClientSignals outputs_{"createOutputVectorSignal"};
  ClientSignals inputs_{"createInputVectorSignal"};
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // `run` reports the failures of its commands on std::cerr: thousands a second, not findings.
  [[maybe_unused]] static const bool quiet = [] {
    std::cerr.setstate(std::ios::badbit);
    return true;
  }();
  Session session;
  Reader in({data, size});
  while (!in.empty()) session.callNext(in);
  session.checkStillServing();
  return 0;
}
