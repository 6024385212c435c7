#include "builtins.hh"
#include "line_lexer.hh"
#include "shown_text.hh"

#include <sot/script/interpreter.hh>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>

namespace sot::script {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxIncludeDepth = 64;
// Lines one call may run, includes counted (this ends a chain of includes that multiplies
// itself), and how long a call may hold a control loop: a command runs between two ticks, and
// one that computes longer than this is stopped at the line it reached. Init scripts, run before
// a loop owns the engine, have no time limit.
constexpr long kMaxLinesPerCall = 20000;
constexpr std::chrono::microseconds kMaxLoopHold{3000};
constexpr std::uintmax_t kMaxScriptBytes = 64u << 20;
// A client's script is read whole between two ticks while a loop ticks: of a command's size.
constexpr std::uintmax_t kMaxClientScriptBytesInLoop = 256u << 10;
constexpr std::size_t kMaxMessage = 2000;

// The time the calling thread has computed: a command preempted by a busy machine is not the
// command's doing, and stopping it half-way for that would leave half a script applied.
std::chrono::nanoseconds threadCpuTime() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return std::chrono::seconds(now.tv_sec) + std::chrono::nanoseconds(now.tv_nsec);
}

std::string boundedMessage(const char* what) {
  const std::string_view message(what);
  if (message.size() <= kMaxMessage) return std::string(message);
  return std::string(message.substr(0, kMaxMessage)) + "... (" + std::to_string(message.size()) + " characters)";
}

// Pops what a scope pushed, however the scope is left.
template <class T> class PushedFor {
 public:
  PushedFor(std::vector<T>& stack, T value) : stack_(stack) { stack_.push_back(std::move(value)); }
  ~PushedFor() { stack_.pop_back(); }
  PushedFor(const PushedFor&) = delete;
  PushedFor& operator=(const PushedFor&) = delete;

 private:
  std::vector<T>& stack_;
};

// `forClientInLoop`: a client's script while a control loop ticks, bounded as a command is.
std::string readScript(const fs::path& path, const std::string& shown, bool forClientInLoop) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  const std::string cannot = "cannot run '" + shownText(shown) + "': ";
  if (ec || !fs::exists(status)) throw graph::GraphError(cannot + "no such file");
  if (!fs::is_regular_file(status)) throw graph::GraphError(cannot + "not a regular file");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (forClientInLoop && !ec && size > kMaxClientScriptBytesInLoop) {
    throw graph::GraphError(cannot + "more than the " + std::to_string(kMaxClientScriptBytesInLoop) +
                            " bytes a client's script may have while a control loop ticks (split it, or run it "
                            "from the init script)");
  }
  if (ec || size > kMaxScriptBytes) {
    throw graph::GraphError(cannot + "larger than " + std::to_string(kMaxScriptBytes >> 20) + " MB");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw graph::GraphError(cannot + "it cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

struct Interpreter::Impl {
  explicit Impl(graph::Engine& engine)
      : engine(engine), executor(engine, [this](const fs::path& path, const std::string& shown, std::string& out) {
          runFile(path, shown, out);
        }) {}

  void runLines(std::string_view text, const std::string& name, int firstLine, const fs::path& folder,
                std::string& out) {
    int number = firstLine;
    std::size_t pos = 0;
    while (pos <= text.size()) {
      const std::size_t end = std::min(text.find('\n', pos), text.size());
      PushedFor<SourceLocation> at(chain, SourceLocation{name, number});
      if (++linesRun > kMaxLinesPerCall) {
        throw ScriptError("more than " + std::to_string(kMaxLinesPerCall) +
                              " script lines in one command (includes counted): split it",
                          chain);
      }
      if (holdsTheLoop && threadCpuTime() > loopDeadline) {
        throw ScriptError("this command held the control loop for more than " + holdText() + ": stopped here; split it",
                          chain);
      }
      try {
        executor.execute(lexLine(text.substr(pos, end - pos)), folder, out);
      } catch (const ScriptError&) {
        throw;
      } catch (const std::exception& e) {
        throw ScriptError(boundedMessage(e.what()), chain);
      } catch (...) {
        throw ScriptError("unexpected error", chain);
      }
      pos = end + 1;
      ++number;
    }
  }

  void runFile(const fs::path& path, const std::string& shown, std::string& out) {
    std::error_code ec;
    const fs::path identity = fs::weakly_canonical(path, ec);
    const auto again = std::find(files.begin(), files.end(), identity);
    if (again != files.end()) {
      // chain holds one line per script being run, plus the text that started them all, if any.
      std::string cycle;
      const std::size_t first = chain.size() - files.size() + static_cast<std::size_t>(again - files.begin());
      for (std::size_t i = first; i < chain.size(); ++i) cycle += chain[i].file + " -> ";
      throw graph::GraphError("run: recursive inclusion of '" + shown + "' (" + cycle + shown + ")");
    }
    if (files.size() >= kMaxIncludeDepth) {
      throw graph::GraphError("run: scripts nested more than " + std::to_string(kMaxIncludeDepth) + " deep");
    }
    const std::string text = readScript(path, shown, engine.caller() != graph::Caller::Local && engine.loopOwned());
    PushedFor<fs::path> running(files, identity);
    runLines(text, shown, 1, path.parent_path(), out);
  }

  // Starts the count of lines, and the clock, of one outermost call.
  void beginCall(const graph::Engine& engine) {
    if (!chain.empty()) return;
    linesRun = 0;
    holdsTheLoop = engine.loopOwned();
    loopDeadline = threadCpuTime() + loopHold;
  }

  std::string holdText() const {
    const auto micro = loopHold.count();
    return micro % 1000 == 0 ? std::to_string(micro / 1000) + " ms" : std::to_string(micro) + " us";
  }

  graph::Engine& engine;
  LineExecutor executor;
  long linesRun = 0;
  bool holdsTheLoop = false;
  std::chrono::microseconds loopHold = kMaxLoopHold;
  std::chrono::nanoseconds loopDeadline{0};  // of this thread's CPU time
  std::vector<SourceLocation> chain;         // the lines being run, outermost first
  std::vector<fs::path> files;               // the scripts being run, to refuse a recursive `run`
};

Interpreter::Interpreter(graph::Engine& engine) : engine_(engine), impl_(new Impl(engine)) {}

void Interpreter::setLoopHoldLimit(std::chrono::microseconds limit) { impl_->loopHold = limit; }

Interpreter::~Interpreter() { delete impl_; }

std::string Interpreter::runText(std::string_view text, const std::string& sourceName) {
  return runText(text, sourceName, 1);
}

std::string Interpreter::runText(std::string_view text, const std::string& sourceName, int firstLine) {
  std::string out;
  impl_->beginCall(engine_);
  try {
    impl_->runLines(text, sourceName, firstLine, fs::path(), out);
  } catch (const ScriptError& e) {
    throw ScriptError(e.message(), e.chain(), out);
  }
  return out;
}

std::string Interpreter::runFile(const std::string& path) {
  std::string out;
  impl_->beginCall(engine_);
  try {
    impl_->runFile(path, path, out);
  } catch (const ScriptError& e) {
    throw ScriptError(e.message(), e.chain(), out);
  } catch (const std::exception& e) {
    throw ScriptError(boundedMessage(e.what()), {SourceLocation{path, 0}}, out);
  }
  return out;
}

graph::Effect Interpreter::effectOf(std::string_view text) const {
  graph::Effect effect = graph::Effect::Describes;
  for (std::size_t pos = 0; pos <= text.size();) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    LexedLine line;
    try {
      line = lexLine(text.substr(pos, end - pos));
    } catch (const graph::GraphError&) {
      return graph::Effect::Changes;
    }
    pos = end + 1;
    if (line.words.empty() || line.words[0].text == "help") continue;
    const std::string& first = line.words[0].text;
    if (first == "get") {
      effect = graph::Effect::Reads;
      continue;
    }
    const std::size_t dot = first.find('.');
    if (findBuiltin(first) || dot == std::string::npos) return graph::Effect::Changes;
    const graph::Entity* entity = engine_.pool().find(first.substr(0, dot));
    const graph::Command* command = entity ? entity->findCommand(first.substr(dot + 1)) : nullptr;
    if (!command || command->changesWith(line.words.size() - 1)) return graph::Effect::Changes;
    if (command->effect != graph::Effect::Describes) effect = graph::Effect::Reads;
  }
  return effect;
}

std::vector<std::string> Interpreter::builtins() {
  std::vector<std::string> names;
  for (const BuiltinInfo& b : builtinTable()) names.emplace_back(b.name);
  return names;
}

}  // namespace sot::script
