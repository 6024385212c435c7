#include "interactive_session.hh"

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <readline/history.h>
#include <readline/readline.h>
#include <unistd.h>

namespace sot::shell {
namespace {

constexpr int kHistoryLines = 1000;

// readline's callbacks are plain functions: they reach the session through these.
script::Interpreter* completingInterpreter = nullptr;
std::vector<std::string> completions;

char* nextCompletion(const char*, int state) {
  static std::size_t next = 0;
  if (state == 0) next = 0;
  return next < completions.size() ? strdup(completions[next++].c_str()) : nullptr;
}

char** completeWord(const char* text, int, int end) {
  rl_attempted_completion_over = 1;
  completions = completingInterpreter->complete(std::string_view(rl_line_buffer, static_cast<std::size_t>(end)));
  if (completions.empty()) return nullptr;
  // "sot." and "dir/" are to be continued, not followed by a blank.
  const char last = completions.size() == 1 ? completions.front().back() : ' ';
  rl_completion_append_character = last == '.' || last == '/' ? '\0' : ' ';
  return rl_completion_matches(text, nextCompletion);
}

std::string historyFile() {
  const char* home = std::getenv("HOME");
  return home && *home ? std::string(home) + "/.sot_shell_history" : std::string();
}

// Ctrl-C at the prompt drops the line being typed, as other shells do; while a line runs it keeps
// its default effect, so that a long `engine.tick` can still be stopped.
void dropTypedLine(int) {
  if (write(STDOUT_FILENO, "\n", 1) < 0) return;
  rl_on_new_line();
  rl_replace_line("", 0);
  rl_redisplay();
}

char* readLineDroppingOnInterrupt(const char* prompt) {
  struct sigaction drop {};
  drop.sa_handler = dropTypedLine;
  sigemptyset(&drop.sa_mask);
  struct sigaction previous {};
  sigaction(SIGINT, &drop, &previous);
  char* line = readline(prompt);
  sigaction(SIGINT, &previous, nullptr);
  return line;
}

bool isBlankLine(const std::string& line) { return line.find_first_not_of(" \t\r") == std::string::npos; }

}  // namespace

bool runInteractiveSession(script::Interpreter& interpreter, ScriptRunner& runner) {
  completingInterpreter = &interpreter;
  rl_readline_name = "sot-shell";
  rl_catch_signals = 0;
  rl_completer_word_break_characters = const_cast<char*>(" \t");
  rl_attempted_completion_function = completeWord;
  const std::string history = historyFile();
  using_history();
  stifle_history(kHistoryLines);
  // append_history needs an existing file.
  if (!history.empty() && read_history(history.c_str()) != 0) write_history(history.c_str());

  bool allSucceeded = true;
  for (int number = 1;; ++number) {
    char* raw = readLineDroppingOnInterrupt("sot> ");
    if (!raw) break;
    const std::string line(raw);
    std::free(raw);
    if (isBlankLine(line)) continue;
    add_history(line.c_str());
    if (!history.empty()) {
      append_history(1, history.c_str());
      history_truncate_file(history.c_str(), kHistoryLines);
    }
    allSucceeded = runner.runLine(line, "<stdin>", number) && allSucceeded;
  }
  std::putchar('\n');
  completingInterpreter = nullptr;
  return allSucceeded;
}

}  // namespace sot::shell
