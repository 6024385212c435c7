#include <sot/client/coshell_client.hh>
#include <sot/coshell/naming.hh>
#include <sot/coshell/orb.hh>

#include "SOT_Server_Command.hh"

#include <cstring>
#include <thread>

namespace sot::client {
namespace {

using Command = CorbaServer::SOT_Server_Command;

Command::CharSeq charSeqOf(std::string_view text) {
  Command::CharSeq seq(static_cast<CORBA::ULong>(text.size()));
  seq.length(static_cast<CORBA::ULong>(text.size()));
  if (!text.empty()) std::memcpy(seq.get_buffer(), text.data(), text.size());
  return seq;
}

std::vector<double> vectorOf(const Command::DoubleSeq& seq) {
  return std::vector<double>(seq.get_buffer(), seq.get_buffer() + seq.length());
}

// Reading and writing signals (and creating them again) gives the same result when repeated;
// a command might not.
enum class Repeat { Safe, OnlyIfNotDelivered };

// Failures that mean the server went away; the request is sent again if `repeat` allows.
bool worthRetrying(const CORBA::SystemException& error, Repeat repeat) {
  const bool serverAway = CORBA::TRANSIENT::_downcast(&error) || CORBA::OBJECT_NOT_EXIST::_downcast(&error) ||
                          CORBA::COMM_FAILURE::_downcast(&error);
  return serverAway && (repeat == Repeat::Safe || error.completed() == CORBA::COMPLETED_NO);
}

}  // namespace

struct CoshellClient::Impl {
  ClientOptions options;
  CORBA::ORB_var orb;
  Command::_var_type server;
  int resolutions = 0;

  std::string target() const {
    if (!options.ior.empty()) return "the coshell at the given IOR";
    return coshell::formatNamePath(options.namePath) + " in the naming service at " + options.namingService;
  }

  void resolve() {
    CORBA::Object_var object;
    if (!options.ior.empty()) {
      try {
        object = orb->string_to_object(options.ior.c_str());
      } catch (const CORBA::Exception& e) {
        throw coshell::CorbaError("the IOR is not valid: " + coshell::describe(e));
      }
    } else {
      CosNaming::NamingContext_var root = coshell::namingRoot(orb, options.namingService);
      object = coshell::resolveName(root, options.namePath);
    }
    try {
      server = Command::_narrow(object);
    } catch (const CORBA::Exception& e) {
      throw coshell::CorbaError("the object bound there does not answer: " + coshell::describe(e));
    }
    if (CORBA::is_nil(server)) throw coshell::CorbaError("the object bound there is not a SOT_Server_Command");
    ++resolutions;
  }

  // Runs `call` on the server, resolving it first when needed and again when it went away.
  template <class Call> auto invoke(Repeat repeat, Call&& call) {
    const auto deadline = std::chrono::steady_clock::now() + options.reconnectTimeout;
    std::string lastFailure;
    while (true) {
      try {
        if (CORBA::is_nil(server)) resolve();
        return call(server.in());
      } catch (const CorbaServer::CommandFailed& failed) {
        throw CommandError(failed.message.in());
      } catch (const CORBA::IMP_LIMIT&) {
        // `run` cannot raise CommandFailed (the IDL is OpenHRP's): this is how it refuses.
        throw CommandError(
            "the coshell refused the command: longer than it accepts, or too many commands "
            "wait for the control loop (the server's log says which)");
      } catch (const coshell::CorbaError& error) {
        lastFailure = error.what();
      } catch (const CORBA::NO_PERMISSION&) {
        // The server serves operators through a Unix socket this client did not come through.
        throw ConnectionError("cannot reach " + target() +
                              ": NO_PERMISSION: this coshell takes commands only through its Unix socket on the "
                              "robot's host (sot-server --operator-socket); observers use NAME-observer");
      } catch (const CORBA::SystemException& error) {
        server = Command::_nil();
        lastFailure = "the call failed: " + coshell::describe(error);
        if (!worthRetrying(error, repeat)) throw ConnectionError("cannot reach " + target() + ": " + lastFailure);
      } catch (const CORBA::Exception& error) {
        server = Command::_nil();
        throw ConnectionError("cannot reach " + target() + ": " + coshell::describe(error));
      }
      if (std::chrono::steady_clock::now() >= deadline)
        throw ConnectionError("cannot reach " + target() + ": " + lastFailure);
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
};

CoshellClient::CoshellClient(ClientOptions options) : impl_(new Impl{std::move(options), {}, {}, 0}) {
  impl_->orb = coshell::initOrb(impl_->options.orbArguments);
}

CoshellClient::~CoshellClient() = default;

void CoshellClient::connect() {
  impl_->invoke(Repeat::Safe, [](Command::_ptr_type) { return 0; });
}

void CoshellClient::run(std::string_view command) {
  const Command::CharSeq cmd = charSeqOf(command);
  impl_->invoke(Repeat::OnlyIfNotDelivered, [&](Command::_ptr_type server) {
    server->run(cmd);
    return 0;
  });
}

std::string CoshellClient::runAndRead(std::string_view command) {
  const Command::CharSeq cmd = charSeqOf(command);
  return impl_->invoke(Repeat::OnlyIfNotDelivered, [&](Command::_ptr_type server) {
    Command::StringStreamer_var output;
    server->runAndRead(cmd, output.out());
    return std::string(reinterpret_cast<const char*>(output->get_buffer()), output->length());
  });
}

std::vector<double> CoshellClient::readVector(std::string_view signalName) {
  const Command::CharSeq name = charSeqOf(signalName);
  return impl_->invoke(Repeat::Safe, [&](Command::_ptr_type server) {
    Command::DoubleSeq_var value;
    server->readVector(name, value.out());
    return vectorOf(value.in());
  });
}

int CoshellClient::createOutputVectorSignal(std::string_view signalName) {
  const Command::CharSeq name = charSeqOf(signalName);
  return impl_->invoke(Repeat::Safe, [&](Command::_ptr_type server) {
    return static_cast<int>(server->createOutputVectorSignal(name));
  });
}

int CoshellClient::createInputVectorSignal(std::string_view signalName) {
  const Command::CharSeq name = charSeqOf(signalName);
  return impl_->invoke(
      Repeat::Safe, [&](Command::_ptr_type server) { return static_cast<int>(server->createInputVectorSignal(name)); });
}

std::vector<double> CoshellClient::readInputVectorSignal(int rank) {
  return impl_->invoke(Repeat::Safe, [&](Command::_ptr_type server) {
    Command::DoubleSeq_var value;
    server->readInputVectorSignal(rank, value.out());
    return vectorOf(value.in());
  });
}

void CoshellClient::writeOutputVectorSignal(int rank, std::span<const double> value) {
  Command::DoubleSeq seq(static_cast<CORBA::ULong>(value.size()));
  seq.length(static_cast<CORBA::ULong>(value.size()));
  if (!value.empty()) std::memcpy(seq.get_buffer(), value.data(), value.size_bytes());
  impl_->invoke(Repeat::Safe, [&](Command::_ptr_type server) {
    server->writeOutputVectorSignal(rank, seq);
    return 0;
  });
}

std::string CoshellClient::target() const { return impl_->target(); }

int CoshellClient::reconnections() const { return impl_->resolutions > 0 ? impl_->resolutions - 1 : 0; }

}  // namespace sot::client
