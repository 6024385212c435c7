#include <sot/coshell/shutdown_signals.hh>

#include <csignal>
#include <pthread.h>
#include <stdexcept>

namespace sot::coshell {
namespace {

sigset_t shutdownSet() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

}  // namespace

ShutdownSignals::ShutdownSignals() {
  const sigset_t set = shutdownSet();
  if (pthread_sigmask(SIG_BLOCK, &set, nullptr) != 0) throw std::runtime_error("cannot block SIGINT and SIGTERM");
}

int ShutdownSignals::wait() {
  const sigset_t set = shutdownSet();
  int received = 0;
  while (sigwait(&set, &received) != 0) {
  }
  return received;
}

}  // namespace sot::coshell
