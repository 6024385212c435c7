#include <sot/coshell/name_keeper.hh>
#include <sot/coshell/naming.hh>
#include <sot/coshell/orb.hh>

#include <omniORB4/omniORB.h>

#include <cerrno>
#include <condition_variable>
#include <iostream>
#include <mutex>
#include <stdexcept>

namespace sot::coshell {
namespace {

// A naming service that is stopped rather than gone accepts calls and never answers: without a
// timeout the thread, and stop() with it, would wait for it forever.
constexpr CORBA::ULong kCallTimeoutMs = 1000;
// After a restart of the naming service, calls may go out on connections to the process that is
// gone, which each failure closes.
constexpr int kAttemptsPerCheck = 3;

// One write, so that the line is never cut by another thread's output (or a reader of the log).
void report(const std::string& line) {
  std::cerr << std::string(program_invocation_short_name) + ": " + line + "\n" << std::flush;
}

// A root context of the keeper's own, every call to which times out. Made from the naming service's
// address when `namingService` is a plain corbaname (what --naming gives), since the ORB resolves
// one by asking the naming service, with no timeout.
CosNaming::NamingContext_var timedRoot(CORBA::ORB_ptr orb, const std::string& namingService) {
  static const std::string corbaname = "corbaname:";
  CosNaming::NamingContext_var root;
  if (namingService.starts_with(corbaname) && namingService.find_first_of("/#") == std::string::npos) {
    const std::string corbaloc = "corbaloc:" + namingService.substr(corbaname.size()) + "/NameService";
    CORBA::Object_var object = orb->string_to_object(corbaloc.c_str());
    root = CosNaming::NamingContext::_unchecked_narrow(object);
  } else {
    root = namingRoot(orb, namingService);
  }
  omniORB::setClientCallTimeout(root, kCallTimeoutMs);
  return root;
}

enum class Binding { Ours, Restored, Another };

Binding restore(CosNaming::NamingContext_ptr root, const std::vector<std::string>& path, CORBA::Object_ptr object) {
  CORBA::Object_var bound = findName(root, path);
  if (CORBA::is_nil(bound)) {
    bindName(root, path, object);
    return Binding::Restored;
  }
  return bound->_is_equivalent(object) ? Binding::Ours : Binding::Another;
}

}  // namespace

NameKeeper::NameKeeper(CORBA::ORB_ptr orb, std::string namingService, std::chrono::milliseconds checkPeriod)
    : orb_(CORBA::ORB::_duplicate(orb)), namingService_(std::move(namingService)), checkPeriod_(checkPeriod) {}

NameKeeper::~NameKeeper() { stop(); }

void NameKeeper::keep(std::vector<std::string> path, CORBA::Object_ptr object) {
  if (thread_.joinable()) throw std::logic_error("NameKeeper::keep called while it runs");
  kept_.push_back({std::move(path), CORBA::Object::_duplicate(object), false});
}

void NameKeeper::start() {
  if (!thread_.joinable()) thread_ = std::jthread([this](const std::stop_token& stop) { run(stop); });
}

void NameKeeper::stop() {
  if (!thread_.joinable()) return;
  thread_.request_stop();
  thread_.join();
}

void NameKeeper::run(const std::stop_token& stop) {
  try {
    CosNaming::NamingContext_var root;
    // Binds what is missing; what failed, or nothing.
    const auto checkNames = [&]() -> std::string {
      try {
        // Resolved again after a failure: the naming service may be a new process by now.
        if (CORBA::is_nil(root)) root = timedRoot(orb_, namingService_);
        for (Kept& kept : kept_) {
          if (kept.leftToAnother) continue;
          const std::string name = formatNamePath(kept.path);
          switch (restore(root, kept.path, kept.object)) {
            case Binding::Ours: break;
            case Binding::Restored:
              report("re-registered " + name + " in the naming service at " + namingService_);
              break;
            case Binding::Another:
              kept.leftToAnother = true;
              report(name + " names another object in the naming service at " + namingService_ +
                     " (a newer server): leaving the name to it");
              break;
          }
        }
        return {};
      } catch (const std::exception& error) {
        root = CosNaming::NamingContext::_nil();
        return error.what();
      } catch (const CORBA::Exception& error) {
        root = CosNaming::NamingContext::_nil();
        return describe(error);
      }
    };
    std::mutex mutex;
    std::condition_variable_any woken;
    std::unique_lock lock(mutex);
    bool away = false;  // said once; quiet until the naming service answers again
    while (true) {
      woken.wait_for(lock, stop, checkPeriod_, [] { return false; });
      if (stop.stop_requested()) return;
      std::string failure = checkNames();
      for (int retry = 1; retry < kAttemptsPerCheck && !failure.empty() && !stop.stop_requested(); ++retry) {
        failure = checkNames();
      }
      if (!failure.empty() && !away) {
        report("lost the naming service at " + namingService_ + " (" + failure + "); re-registering once it answers");
      }
      away = !failure.empty();
    }
  } catch (const std::exception& error) {
    report(std::string("cannot keep its names bound in the naming service: ") + error.what());
  } catch (...) {
    report("cannot keep its names bound in the naming service");
  }
}

}  // namespace sot::coshell
