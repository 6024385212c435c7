#include <sot/core/tools/tracer_writer.hh>

#include <sot/core/tools/tracer_ring.hh>
#include <sot/graph/types.hh>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <pthread.h>
#include <sched.h>
#include <sys/stat.h>
#include <unistd.h>
#include <mutex>
#include <vector>

namespace sot::core {
namespace {

using File = std::unique_ptr<std::FILE, int (*)(std::FILE*)>;

// Writes rows [first, first + count) of `ring` as CSV lines, oldest first, leaving out those the
// ring has come round onto; returns how many it left out.
long writeRows(std::FILE* file, const TracerRing* ring, long first, long count) {
  if (!ring) return 0;
  std::vector<double> values(static_cast<std::size_t>(ring->width()));
  long lost = 0;
  for (long row = first; row < first + count; ++row) {
    if (!ring->read(row, values)) {
      ++lost;
      continue;
    }
    std::fprintf(file, "%.17g", values[0]);
    for (std::size_t i = 1; i < values.size(); ++i) std::fprintf(file, ",%.17g", values[i]);
    std::fputc('\n', file);
  }
  return lost;
}

struct Dump {
  File file;
  std::string path;
  std::string header;
  std::shared_ptr<const TracerRing> ring;
  long first;
  long count;
};

// Empties the file (unless it is a FIFO or a device), writes the dump into it and closes it (when
// `dump` goes); returns what it wrote. Throws GraphError if it cannot.
std::string writeDump(Dump dump, const std::string& owner) {
  struct stat status {};
  const int fd = fileno(dump.file.get());
  if (fstat(fd, &status) == 0 && S_ISREG(status.st_mode) && ftruncate(fd, 0) != 0) {
    throw graph::GraphError(owner + ".dump: cannot empty '" + dump.path + "'");
  }
  std::fprintf(dump.file.get(), "%s\n", dump.header.c_str());
  const long lost = writeRows(dump.file.get(), dump.ring.get(), dump.first, dump.count);
  const bool flushed = std::fflush(dump.file.get()) == 0;
  if (!flushed) throw graph::GraphError(owner + ".dump: writing '" + dump.path + "' failed");
  std::string report = std::to_string(dump.count - lost) + " rows written to " + dump.path + "\n";
  if (lost > 0) {
    report += std::to_string(lost) + " rows left out: the ring buffer came round onto them before they were " +
              "written (a larger bufferSize, or a dump sooner, keeps them)\n";
  }
  return report;
}

}  // namespace

TracerWriter::TracerWriter(std::string owner) : owner_(std::move(owner)) {}

namespace {

// The dumps of destroyed writers, until they are written; destroyed (waiting for each) as the
// process exits or this plugin is unloaded, before the code the dumps run goes away.
class UnfinishedDumps {
 public:
  ~UnfinishedDumps() {
    for (std::future<std::string>& dump : dumps_) dump.wait();
  }
  void adopt(std::future<std::string> dump) {
    const std::lock_guard lock(mutex_);
    std::erase_if(dumps_, [](const std::future<std::string>& done) {
      return done.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
    });
    dumps_.push_back(std::move(dump));
  }

 private:
  std::mutex mutex_;
  std::vector<std::future<std::string>> dumps_;
};

UnfinishedDumps& unfinishedDumps() {
  static UnfinishedDumps dumps;
  return dumps;
}

}  // namespace

TracerWriter::~TracerWriter() {
  if (writing_.valid()) unfinishedDumps().adopt(std::move(writing_));
}

void TracerWriter::queue(const std::string& path, std::string header, std::shared_ptr<const TracerRing> ring) {
  // Opened here, so that a path that cannot be written is the caller's error, but not emptied: a
  // dump queued before this one may still be writing the same file.
  // Opening never waits: a FIFO with no reader is refused at once instead of holding the opening
  // thread (the control loop's) until one comes. The rows are written by the writer's thread.
  const int descriptor = ::open(path.c_str(), O_WRONLY | O_CREAT | O_NONBLOCK | O_NOCTTY | O_CLOEXEC, 0644);
  if (descriptor < 0) throw graph::GraphError(owner_ + ".dump: cannot write '" + path + "': " + std::strerror(errno));
  const int flags = ::fcntl(descriptor, F_GETFL);
  File file(flags >= 0 && ::fcntl(descriptor, F_SETFL, flags & ~O_NONBLOCK) == 0 ? fdopen(descriptor, "w") : nullptr,
            &std::fclose);
  if (!file) {
    ::close(descriptor);
    throw graph::GraphError(owner_ + ".dump: cannot write '" + path + "'");
  }
  const long count = ring ? ring->rowsKept() : 0;
  const long first = ring ? ring->rowsPushed() - count : 0;
  Dump dump{std::move(file), path, std::move(header), std::move(ring), first, count};
  writing_ = std::async(std::launch::async,
                        [dump = std::move(dump), previous = std::move(writing_), owner = owner_]() mutable {
                          // In turn: this dump's file may be the one the previous dump writes.
                          std::string report, failures;
                          if (previous.valid()) {
                            try {
                              report = previous.get();
                            } catch (const std::exception& e) {
                              failures = std::string(e.what()) + "\n";
                            }
                          }
                          // Idle priority: formatting takes tens of milliseconds of a core the control loop may need.
                          const sched_param idle{};
                          pthread_setschedparam(pthread_self(), SCHED_IDLE, &idle);
                          try {
                            report += writeDump(std::move(dump), owner);
                          } catch (const std::exception& e) {
                            throw graph::GraphError(failures + report + e.what());
                          }
                          if (!failures.empty()) throw graph::GraphError(failures + report);
                          return report;
                        });
}

std::string TracerWriter::wait() {
  if (!writing_.valid()) return "no dump under way\n";
  return writing_.get();
}

std::optional<std::string> TracerWriter::wait(std::chrono::milliseconds timeout) {
  if (writing_.valid() && writing_.wait_for(timeout) != std::future_status::ready) return std::nullopt;
  return wait();
}

}  // namespace sot::core
