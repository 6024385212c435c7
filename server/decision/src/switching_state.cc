#include <sot/decision/context.hh>
#include <sot/decision/switching_state.hh>

#include <algorithm>
#include <sstream>
#include <utility>

namespace sot::decision {
namespace {

std::string lineOf(const std::string& text, int number) {
  std::istringstream in(text);
  std::string line;
  for (int i = 0; i < number && std::getline(in, line); ++i) {
  }
  const std::size_t first = line.find_first_not_of(" \t");
  const std::size_t last = line.find_last_not_of(" \t\r");
  return first == std::string::npos ? std::string() : line.substr(first, last - first + 1);
}

// The first line that is more than blanks and a comment.
int firstCommandLine(const std::string& text) {
  std::istringstream in(text);
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    const std::string code = line.substr(0, line.find('#'));
    if (code.find_first_not_of(" \t\r") != std::string::npos) return number;
  }
  return 1;
}

// The coshell names the script "<coshell>" and its lines from 1 ("<coshell>:3: unknown entity…",
// the prefix left out when the script has one line); the message names the file and quotes the line.
std::string scriptFailure(const std::string& what, const std::string& path, const std::string& text,
                          std::string message) {
  static const std::string prefix = "<coshell>:";
  const std::size_t at = message.find(prefix);
  const std::size_t digits = at == std::string::npos ? 0 : at + prefix.size();
  const std::size_t end = at == std::string::npos ? 0 : message.find_first_not_of("0123456789", digits);
  int line = 0;
  if (at != std::string::npos && end != std::string::npos && end > digits && message.compare(end, 2, ": ") == 0) {
    line = std::stoi(message.substr(digits, end - digits));
  } else {
    line = firstCommandLine(text);
    message = "<coshell>:" + std::to_string(line) + ": " + message;
  }
  for (std::size_t at; (at = message.find("<coshell>")) != std::string::npos;) message.replace(at, 9, path);
  return "the " + what + " script failed at `" + lineOf(text, line) + "`: " + message;
}

}  // namespace

SwitchingState::SwitchingState(std::string what, std::string path, const std::string& text)
    : what_(std::move(what)), path_(std::move(path)), text_(text) {}

std::optional<Finished> SwitchingState::step(Context& context) {
  if (!ran_) {
    // The stack's tasks before, to tell later whether a script whose sending failed had run.
    if (!tasksBefore_) tasksBefore_ = stackTasks(context.read("sot.display"));
    bool hadRun = false;
    if (fateUnknown_) {
      const std::string display = context.read("sot.display");
      const std::vector<std::string> pushed = pushedTasks(text_);
      const bool pushedWereThere = std::ranges::all_of(pushed, [this](const std::string& task) {
        return std::ranges::find(*tasksBefore_, task) != tasksBefore_->end();
      });
      hadRun = pushedWereThere ? stackTasks(display) != *tasksBefore_ : stackHas(display, pushed);
      fateUnknown_ = false;
    }
    if (hadRun) {
      ran_ = "the " + what_ + " script " + path_ + " had run before the connection failed";
    } else {
      try {
        context.coshell->runAndRead(text_);
        ran_ = "ran the " + what_ + " script " + path_;
      } catch (const client::CommandError& error) {
        throw Failure(scriptFailure(what_, path_, text_, error.what()));
      } catch (const client::ConnectionError& error) {
        fateUnknown_ = true;
        throw Unreachable("running the " + what_ + " script " + path_ + ": " + error.what() +
                          " (it may have run: the stack is checked first)");
      }
    }
  }
  context.robotTime();
  return Finished{Outcome::ScriptRan, *ran_};
}

}  // namespace sot::decision
