// The answers the coshell servant keeps for text that only describes the graph, in process: the
// test thread calls the servant as a CORBA thread would while a TickLoop owns the engine. A kept
// answer is what the loop gives, shows every command posted before the call (by any servant),
// and a command that may change the graph always runs on the loop's thread, never the caller's.
#include "command_servant.hh"

#include <sot/coshell/coshell_entity.hh>
#include <sot/coshell/tick_loop.hh>
#include <sot/script/interpreter.hh>

#include <gtest/gtest.h>

#include <chrono>
#include <mutex>
#include <utility>
#include <thread>
#include <vector>

namespace sot::coshell {
namespace {

// Records the thread each of its commands runs on, and the thread that ticks it.
class ThreadRecorder final : public graph::Entity {
 public:
  explicit ThreadRecorder(const std::string& name) : graph::Entity(name) {
    addCommand(
        "describe", {}, "a description: kept", [this](const graph::CommandArgs&) { return ranHere("a recorder\n"); },
        graph::Effect::Describes);
    addCommand(
        "read", {}, "a read of the moment: not kept", [this](const graph::CommandArgs&) { return ranHere("now\n"); },
        graph::Effect::Reads);
    addCommand("change", {}, "a change", [this](const graph::CommandArgs&) { return ranHere(""); });
  }
  int tickPriority() const override { return 0; }
  void onTick(graph::Time) override {
    std::lock_guard lock(mutex_);
    tickThread_ = std::this_thread::get_id();
  }
  std::vector<std::thread::id> commandThreads() {
    std::lock_guard lock(mutex_);
    return commandThreads_;
  }
  std::thread::id tickThread() {
    std::lock_guard lock(mutex_);
    return tickThread_;
  }

 private:
  std::string ranHere(std::string output) {
    std::lock_guard lock(mutex_);
    commandThreads_.push_back(std::this_thread::get_id());
    return output;
  }
  std::mutex mutex_;
  std::vector<std::thread::id> commandThreads_;
  std::thread::id tickThread_;
};

CommandServant::CharSeq charSeq(const std::string& text) {
  CommandServant::CharSeq chars(static_cast<CORBA::ULong>(text.size()));
  chars.length(static_cast<CORBA::ULong>(text.size()));
  std::copy(text.begin(), text.end(), chars.get_buffer());
  return chars;
}

class KeptAnswersTest : public ::testing::Test {
 protected:
  KeptAnswersTest() {
    interpreter.runText("loadPlugin sot-test-entities\nnew VectorSource src\nset src.value [2](1,2)");
    engine.pool().add(std::make_unique<CoshellEntity>(), "Coshell");
    recorder = &static_cast<ThreadRecorder&>(engine.pool().add(std::make_unique<ThreadRecorder>("rec"), "Recorder"));
    loop.start();
    while (recorder->tickThread() == std::thread::id()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }

  std::string runAndRead(CommandServant& servant, const std::string& text) {
    CorbaServer::SOT_Server_Command::StringStreamer_var output;
    servant.runAndRead(charSeq(text), output.out());
    return std::string(reinterpret_cast<const char*>(output->get_buffer()), output->length());
  }
  std::string runAndRead(const std::string& text) { return runAndRead(operatorServant, text); }
  // What the interpreter prints for `text` in a job of its own, as the servant's first call does.
  std::string throughTheLoop(const std::string& text) {
    return engine.execute([&] { return interpreter.runText(text, "<coshell>"); });
  }
  // "N calls answered from a kept answer, …": N (a read: the answers kept still hold after it).
  long answeredFromKept() { return std::stol(runAndRead("coshell.answers")); }

  graph::Engine engine;
  script::Interpreter interpreter{engine};
  TickLoop loop{engine};
  CommandServant operatorServant{engine, interpreter, [this] { loop.wake(); }, "coshell"};
  CommandServant observerServant{engine, interpreter, [this] { loop.wake(); }, "coshell", graph::Caller::Observer};
  ThreadRecorder* recorder = nullptr;
};

TEST_F(KeptAnswersTest, ADescriptionIsAnsweredFromItsFirstAnswerUntilTheNextCommand) {
  EXPECT_EQ(runAndRead("rec.describe"), "a recorder\n");
  ASSERT_EQ(recorder->commandThreads().size(), 1u);
  EXPECT_EQ(recorder->commandThreads()[0], recorder->tickThread()) << "the first call goes through the loop";
  const std::uint64_t structure = engine.structureChanges();
  for (int i = 0; i < 20; ++i) EXPECT_EQ(runAndRead("rec.describe"), "a recorder\n");
  EXPECT_EQ(recorder->commandThreads().size(), 1u) << "answered without running the command again";
  EXPECT_EQ(engine.structureChanges(), structure) << "and without posting a job";
  EXPECT_EQ(answeredFromKept(), 20);

  // A read through the loop (coshell.answers was one) changed nothing: the answer still holds.
  EXPECT_EQ(runAndRead("rec.read"), "now\n");
  EXPECT_EQ(runAndRead("rec.describe"), "a recorder\n");
  EXPECT_EQ(recorder->commandThreads().size(), 2u);
  // A command that may change the graph, even one not waited for, and the next call goes through
  // the loop, after it.
  operatorServant.run(charSeq("rec.change"));
  EXPECT_EQ(runAndRead("rec.describe"), "a recorder\n");
  EXPECT_EQ(recorder->commandThreads().size(), 4u) << "the change, then the description again";
  EXPECT_EQ(runAndRead("rec.describe"), "a recorder\n");
  EXPECT_EQ(recorder->commandThreads().size(), 4u);
  // The text is the key: another spelling goes through the loop once on its own.
  EXPECT_EQ(runAndRead("rec.describe # again"), "a recorder\n");
  EXPECT_EQ(runAndRead("rec.describe # again"), "a recorder\n");
  EXPECT_EQ(recorder->commandThreads().size(), 5u);
  EXPECT_EQ(answeredFromKept(), 23);
}

TEST_F(KeptAnswersTest, AKeptAnswerShowsEveryCommandPostedBeforeItByAnotherClient) {
  const auto fromAnotherClient = [this](const std::string& text) {
    std::thread([&] { operatorServant.run(charSeq(text)); }).join();  // run: posted, not waited for
  };
  runAndRead(observerServant, "help");  // a servant finds the answers kept with its first read
  for (int k = 0; k < 20; ++k) {
    const std::string name = "made" + std::to_string(k);
    const std::string list = runAndRead("pool.list");
    const std::string signals = runAndRead("src.signals");
    EXPECT_EQ(list.find(name + " (VectorSource)"), std::string::npos);
    // From the first answers now, for the observer too: a description is the same for any caller.
    const long before = answeredFromKept();
    EXPECT_EQ(runAndRead("pool.list"), list);
    EXPECT_EQ(runAndRead(observerServant, "pool.list"), list);
    EXPECT_EQ(runAndRead("src.signals"), signals);
    EXPECT_EQ(answeredFromKept(), before + 3);

    fromAnotherClient("new VectorSource " + name + "\nplug " + name + ".out src.value");
    EXPECT_NE(runAndRead(observerServant, "pool.list").find(name + " (VectorSource)\n"), std::string::npos);
    EXPECT_NE(runAndRead("src.signals").find("<- " + name + ".out"), std::string::npos);
    EXPECT_EQ(runAndRead("help " + name), throughTheLoop("help " + name));
    fromAnotherClient("unplug src.value\ndestroy " + name);
    EXPECT_EQ(runAndRead("pool.list"), list) << "k " << k;
    EXPECT_EQ(runAndRead("src.signals"), signals) << "k " << k;
    EXPECT_THROW(runAndRead("help " + name), CorbaServer::CommandFailed);  // a failure is not kept
  }
}

TEST_F(KeptAnswersTest, CommandsThatMayChangeTheGraphAlwaysRunOnTheLoopsThread) {
  // Each text, and how many of the recorder's commands it runs.
  const std::vector<std::pair<std::string, std::size_t>> texts{
      {"rec.change", 1},        {"rec.read", 1},         {"rec.describe\nrec.change", 2}, {"help\nrec.change", 1},
      {"# why\nrec.change", 1}, {"rec.change\nhelp", 1}, {"rec.describe\nrec.read", 2}};
  std::size_t runs = 0;
  for (int round = 0; round < 5; ++round) {
    for (const auto& [text, commands] : texts) {
      runAndRead(text);
      operatorServant.run(charSeq(text));
      runs += 2 * commands;
    }
  }
  throughTheLoop("");  // after the last `run`
  const std::vector<std::thread::id> threads = recorder->commandThreads();
  EXPECT_EQ(threads.size(), runs) << "every command ran, every time";
  for (const std::thread::id& thread : threads) {
    EXPECT_EQ(thread, recorder->tickThread());
    EXPECT_NE(thread, std::this_thread::get_id());
  }
  EXPECT_EQ(answeredFromKept(), 0) << "none of these texts was answered from a kept answer";
}

TEST_F(KeptAnswersTest, KeptAnswersEqualWhatTheLoopGives) {
  const std::vector<std::string> texts{"help",
                                       "help new",
                                       "help src",
                                       "help src.out",
                                       "src.help",
                                       "src.signals",
                                       "pool.list",
                                       "pool.listTask",
                                       "pool.graph",
                                       "coshell.help",
                                       "help\npool.list # both",
                                       "  pool.list  "};
  // The first answers, each kept beside the others: a description changes nothing.
  for (const std::string& text : texts) runAndRead(text);
  std::vector<std::string> kept;
  for (const std::string& text : texts) kept.push_back(runAndRead(text));
  EXPECT_EQ(answeredFromKept(), static_cast<long>(texts.size()));
  for (std::size_t i = 0; i < texts.size(); ++i) EXPECT_EQ(kept[i], throughTheLoop(texts[i])) << texts[i];
}

TEST_F(KeptAnswersTest, NothingIsKeptWithoutALoop) {
  loop.stop();  // from now on scripts may change the graph directly, without a job
  runAndRead("rec.describe");
  runAndRead("rec.describe");
  EXPECT_EQ(recorder->commandThreads().size(), 2u);
  EXPECT_EQ(answeredFromKept(), 0);
}

}  // namespace
}  // namespace sot::coshell
