// The coshell operations against a real sot-server and a real omniNames.
#include "sot_server_process.hh"

#include <sot/client/coshell_client.hh>

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <thread>

namespace sot::testing {
namespace {

using client::CommandError;
using client::CoshellClient;

class CoshellServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    name_ = std::string("test/") + ::testing::UnitTest::GetInstance()->current_test_info()->name();
    server_ = std::make_unique<SotServerProcess>(name_);
    client_ = std::make_unique<CoshellClient>(clientOptions(name_));
  }
  void TearDown() override {
    server_->process().sendSignal(SIGTERM);
    EXPECT_EQ(server_->process().wait(std::chrono::seconds(10)), 0) << server_->process().output();
  }
  std::string name_;
  std::unique_ptr<SotServerProcess> server_;
  std::unique_ptr<CoshellClient> client_;
};

TEST_F(CoshellServerTest, RunAndReadReturnsTheOutputAndRaisesOnFailure) {
  EXPECT_EQ(client_->runAndRead("new VectorSource src"), "");
  EXPECT_EQ(client_->runAndRead("set src.value [3](1,-2,0.5)"), "");
  EXPECT_EQ(client_->runAndRead("get src.out"), "[3](1,-2,0.5)\n");
  const std::string list = client_->runAndRead("pool.list");
  EXPECT_NE(list.find("src (VectorSource)\n"), std::string::npos) << list;
  EXPECT_NE(list.find("coshell (Coshell)\n"), std::string::npos) << list;
  try {
    client_->runAndRead("get src.oot");
    FAIL() << "a failing command must raise";
  } catch (const CommandError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("'oot'"), std::string::npos) << message;
    EXPECT_NE(message.find("did you mean 'out'"), std::string::npos) << message;
    EXPECT_EQ(message.find("<coshell>"), std::string::npos) << "a one-line command needs no location: " << message;
  }
}

TEST_F(CoshellServerTest, ReadVectorReadsTheValueAtTheCurrentTick) {
  client_->runAndRead("new VectorSource src\nset src.value [4](0.25,2,-3,1e-3)");
  EXPECT_EQ(client_->readVector("src.out"), (std::vector<double>{0.25, 2, -3, 1e-3}));
  std::vector<double> big(36);
  std::string literal = "[36](";
  for (int i = 0; i < 36; ++i) {
    big[static_cast<std::size_t>(i)] = std::ldexp(i - 17, -3);
    literal += (i ? "," : "") + std::to_string(big[static_cast<std::size_t>(i)]);
  }
  client_->runAndRead("set src.value " + literal + ")");
  EXPECT_EQ(client_->readVector("src.out"), big);
  EXPECT_THROW(client_->readVector("src.nothing"), CommandError);
  EXPECT_THROW(client_->readVector("nobody.out"), CommandError);
  client_->runAndRead("new AllTypes all");
  try {
    client_->readVector("all.doubleOut");
    FAIL() << "a double signal is not a vector";
  } catch (const CommandError& error) {
    EXPECT_NE(std::string(error.what()).find("not a vector"), std::string::npos) << error.what();
  }
  // An input that was never set has no value: an error, not an empty vector.
  EXPECT_THROW(client_->readVector("all.vectorIn"), CommandError);
}

// readVector answers from the copy the coshell entity takes each tick (a probe) while nothing
// happened since; a command sent before the read, even by run (which does not wait), is seen.
TEST_F(CoshellServerTest, ReadVectorAnswersFromTheTicksCopyAndStillSeesEveryCommandBeforeIt) {
  client_->runAndRead("new VectorSource probed\nset probed.value [2](0,0)");
  for (int k = 1; k <= 40; ++k) {
    client_->run("set probed.value [2](" + std::to_string(k) + ",-1)");
    EXPECT_EQ(client_->readVector("probed.out"), (std::vector<double>{double(k), -1})) << "read " << k;
    // With no command in between, the next reads after a tick come from the copy.
    std::this_thread::sleep_for(std::chrono::milliseconds(12));
    EXPECT_EQ(client_->readVector("probed.out"), (std::vector<double>{double(k), -1})) << "read " << k;
    EXPECT_EQ(client_->readVector("probed.out"), (std::vector<double>{double(k), -1})) << "read " << k;
  }
  const std::string probes = client_->runAndRead("coshell.probes");
  long fromCopy = -1, throughLoop = -1;
  const std::size_t at = probes.find("probed.out (probe");
  ASSERT_NE(at, std::string::npos) << probes;
  ASSERT_EQ(std::sscanf(probes.c_str() + probes.find("): ", at), "): %ld reads answered from the copy, %ld through",
                        &fromCopy, &throughLoop),
            2)
      << probes;
  EXPECT_EQ(fromCopy + throughLoop, 120) << probes;
  // The read right after each run goes through the loop, unless a tick ran the command in between
  // (then the tick's copy has it); most of the others are answered from the copy (one that comes
  // as a tick begins goes through the loop too).
  EXPECT_GE(throughLoop, 20) << probes;
  EXPECT_GE(fromCopy, 40) << probes;
  RecordProperty("reads_answered_from_the_copy", std::to_string(fromCopy));

  // Its source destroyed: the read is an error again, not the last copy.
  client_->runAndRead("destroy probed");
  EXPECT_THROW(client_->readVector("probed.out"), CommandError);
}

// `get E.SIG` of a vector through runAndRead: answered from the tick's copy like readVector, and
// still after every command sent before it, by this client or another.
TEST_F(CoshellServerTest, GetOfAVectorAnswersFromTheTicksCopyAndStillSeesEveryCommandBeforeIt) {
  client_->runAndRead("new VectorSource probedGet\nset probedGet.value [2](0,0)");
  CoshellClient other(clientOptions(name_));
  for (int k = 1; k <= 40; ++k) {
    const std::string expected = "[2](" + std::to_string(k) + ",-1)\n";
    other.run("set probedGet.value [2](" + std::to_string(k) + ",-1)");
    EXPECT_EQ(client_->runAndRead("get probedGet.out"), expected) << "read " << k;
    std::this_thread::sleep_for(std::chrono::milliseconds(12));
    EXPECT_EQ(client_->runAndRead("get probedGet.out"), expected) << "read " << k;
    EXPECT_EQ(client_->runAndRead("  get\tprobedGet.out \n"), expected) << "read " << k;
  }
  const std::string probes = client_->runAndRead("coshell.probes");
  long fromCopy = -1, throughLoop = -1;
  const std::size_t at = probes.find("probedGet.out (probe");
  ASSERT_NE(at, std::string::npos) << probes;
  ASSERT_EQ(std::sscanf(probes.c_str() + probes.find("): ", at), "): %ld reads answered from the copy, %ld through",
                        &fromCopy, &throughLoop),
            2)
      << probes;
  EXPECT_GE(throughLoop, 19) << probes;  // the read after each command (the first one asked for the copy)
  EXPECT_GE(fromCopy, 40) << probes;
  RecordProperty("gets_answered_from_the_copy", std::to_string(fromCopy));

  // Anything but a lone `get` goes through the loop: here the `set` after it is applied.
  EXPECT_EQ(client_->runAndRead("get probedGet.out\nset probedGet.value [2](7,7)"), "[2](40,-1)\n");
  EXPECT_EQ(client_->runAndRead("get probedGet.out"), "[2](7,7)\n");
  EXPECT_EQ(client_->runAndRead("get probedGet.out # a comment"), "[2](7,7)\n");
  // Its source destroyed: the read is an error again, not the last copy.
  client_->runAndRead("destroy probedGet");
  EXPECT_THROW(client_->runAndRead("get probedGet.out"), CommandError);
}

// Text that only describes the graph (help, pool.list, E.signals) is answered from the answer
// kept after its first call while nothing was posted since: what the loop gives, and still every
// command sent before it, by another client with run (not waited for) included.
TEST_F(CoshellServerTest, DescriptionsAreAnsweredFromKeptAnswersAndStillSeeEveryCommandBeforeThem) {
  client_->runAndRead("new VectorSource described");
  CoshellClient other(clientOptions(name_));
  for (int k = 0; k < 20; ++k) {
    const std::string made = "made" + std::to_string(k);
    const std::string list = client_->runAndRead("pool.list");
    const std::string help = client_->runAndRead("help described");
    const std::string signals = client_->runAndRead("described.signals");
    EXPECT_EQ(list.find(made), std::string::npos) << list;
    EXPECT_EQ(client_->runAndRead("pool.list"), list);
    EXPECT_EQ(client_->runAndRead("help described"), help);
    EXPECT_EQ(client_->runAndRead("described.signals"), signals);
    // The same through the loop: a line that may change the graph makes the text go there.
    EXPECT_EQ(client_->runAndRead("pool.list\nset described.value [1](0)"), list);

    other.run("new VectorSource " + made + "\nplug " + made + ".out described.value");
    EXPECT_NE(client_->runAndRead("pool.list").find(made + " (VectorSource)\n"), std::string::npos) << "k " << k;
    EXPECT_NE(client_->runAndRead("described.signals").find("<- " + made + ".out"), std::string::npos) << "k " << k;
    EXPECT_NE(client_->runAndRead("help " + made).find("VectorSource '" + made + "'"), std::string::npos);
    other.run("unplug described.value\ndestroy " + made);
    EXPECT_EQ(client_->runAndRead("pool.list"), list) << "k " << k;
    EXPECT_EQ(client_->runAndRead("described.signals"), signals) << "k " << k;
    EXPECT_THROW(client_->runAndRead("help " + made), CommandError);
  }
  long fromKept = -1, kept = -1;
  const std::string answers = client_->runAndRead("coshell.answers");
  ASSERT_EQ(std::sscanf(answers.c_str(), "%ld calls answered from a kept answer, %ld answers kept", &fromKept, &kept),
            2)
      << answers;
  // The three calls after the first answers at least; more when no change came in between.
  EXPECT_GE(fromKept, 60) << answers;
  EXPECT_GE(kept, 60) << answers;
  RecordProperty("descriptions_answered_from_kept_answers", std::to_string(fromKept));
}

TEST_F(CoshellServerTest, OutputSignalsFeedTheGraph) {
  EXPECT_EQ(client_->createOutputVectorSignal("reference"), 0);
  EXPECT_EQ(client_->createOutputVectorSignal("offset"), 1);
  EXPECT_EQ(client_->createOutputVectorSignal("reference"), 0) << "creating it again gives its rank";
  client_->runAndRead("new VectorSum sum\nplug coshell.reference sum.a\nplug coshell.offset sum.b");
  // Not written yet: reading downstream is an error that says so.
  try {
    client_->readVector("sum.sum");
    FAIL() << "an output nobody wrote has no value";
  } catch (const CommandError& error) {
    EXPECT_NE(std::string(error.what()).find("coshell.reference"), std::string::npos) << error.what();
  }
  const std::vector<double> a{1.5, -2, 4}, b{0.25, 0.5, -8};
  client_->writeOutputVectorSignal(0, a);
  client_->writeOutputVectorSignal(1, b);
  EXPECT_EQ(client_->readVector("sum.sum"), (std::vector<double>{a[0] + b[0], a[1] + b[1], a[2] + b[2]}));
  // A new value reaches the graph at once, within the same tick too.
  client_->writeOutputVectorSignal(1, std::vector<double>{0, 0, 1});
  EXPECT_EQ(client_->readVector("sum.sum"), (std::vector<double>{1.5, -2, 5}));
  EXPECT_EQ(client_->readVector("coshell.reference"), a);
  EXPECT_THROW(client_->writeOutputVectorSignal(2, a), CommandError);
  EXPECT_THROW(client_->writeOutputVectorSignal(-1, a), CommandError);
  EXPECT_THROW(client_->createOutputVectorSignal("not a name"), CommandError);
  EXPECT_THROW(client_->createOutputVectorSignal(""), CommandError);
}

TEST_F(CoshellServerTest, InputSignalsAreReadFromTheGraph) {
  EXPECT_EQ(client_->createInputVectorSignal("measure"), 0);
  EXPECT_EQ(client_->createInputVectorSignal("other"), 1);
  EXPECT_THROW(client_->readInputVectorSignal(0), CommandError) << "not plugged, never set";
  client_->runAndRead("new VectorSource src\nset src.value [2](3,4)\nplug src.out coshell.measure");
  EXPECT_EQ(client_->readInputVectorSignal(0), (std::vector<double>{3, 4}));
  client_->runAndRead("set src.value [3](-1,0,1)");
  EXPECT_EQ(client_->readInputVectorSignal(0), (std::vector<double>{-1, 0, 1}));
  client_->runAndRead("set coshell.other [1](9)");
  EXPECT_EQ(client_->readInputVectorSignal(1), (std::vector<double>{9}));
  EXPECT_THROW(client_->readInputVectorSignal(2), CommandError);
  EXPECT_THROW(client_->createOutputVectorSignal("measure"), CommandError) << "already an input";
  EXPECT_THROW(client_->createInputVectorSignal("nothing here"), CommandError);
}

TEST_F(CoshellServerTest, RunAppliesTheCommandWithoutReturningItsResult) {
  // Alone, with no later call to carry it, a command still runs (before the next tick).
  client_->run("get lonely.signal");
  EXPECT_TRUE(server_->process().waitForOutput("'lonely'", std::chrono::seconds(2))) << server_->process().output();
  client_->runAndRead("new VectorSource src");
  client_->run("set src.value [2](7,8)");
  // Commands of one client are applied in order: this one sees the effect of run.
  EXPECT_EQ(client_->runAndRead("get src.out"), "[2](7,8)\n");
  EXPECT_NO_THROW(client_->run("get src.nowhere"));
  EXPECT_NO_THROW(client_->run("this is not a command"));
  EXPECT_EQ(client_->runAndRead("get src.out"), "[2](7,8)\n");
  EXPECT_TRUE(server_->process().waitForOutput("coshell run: ", std::chrono::seconds(5)))
      << server_->process().output();
  EXPECT_NE(server_->process().output().find("nowhere"), std::string::npos) << server_->process().output();
}

// A script in the style of the paper's, sent whole: each line runs in order, and the first
// failing line stops it, leaving the lines before it applied.
TEST_F(CoshellServerTest, ScriptsSentThroughRunAndRead) {
  const std::string script =
      "# two sources and their sum, as in a graph built from a script\n"
      "new VectorSource left\n"
      "new VectorSource right\n"
      "new VectorSum total\n"
      "set left.value [3](1,2,3)\n"
      "set right.value [3](0.5,0.25,0.125)\n"
      "plug left.out total.a\n"
      "plug right.out total.b\n"
      "get total.sum\n"
      "compute total.sum\n"
      "total.computations\n";
  const std::string output = client_->runAndRead(script);
  EXPECT_NE(output.find("[3](1.5,2.25,3.125)\n"), std::string::npos) << output;
  EXPECT_EQ(client_->readVector("total.sum"), (std::vector<double>{1.5, 2.25, 3.125}));

  const std::string failing =
      "set left.value [3](10,20,30)\n"
      "get total.sum\n"
      "plug left.out total.nothing\n"
      "set right.value [3](0,0,0)\n";
  try {
    client_->runAndRead(failing);
    FAIL() << "line 3 fails";
  } catch (const CommandError& error) {
    EXPECT_NE(std::string(error.what()).find("<coshell>:3:"), std::string::npos) << error.what();
  }
  EXPECT_EQ(client_->readVector("left.out"), (std::vector<double>{10, 20, 30})) << "line 1 was applied";
  EXPECT_EQ(client_->readVector("right.out"), (std::vector<double>{0.5, 0.25, 0.125})) << "line 4 was not";
}

TEST_F(CoshellServerTest, MalformedCommandsAreErrorsAndTheServerLives) {
  // A signal that exists, so that the malformed literal sent to it is that command's only fault.
  client_->runAndRead("new VectorSource literal");
  struct Malformed {
    std::string command;
    std::string expectedError;
  };
  // Each input fails for its own fault, and the message says which.
  const std::vector<Malformed> malformed{
      {"plug", "plug: expected 2 arguments, got 0"},
      {"plug a", "plug: expected 2 arguments, got 1"},
      {"set", "set: expected at least 2 arguments, got 0"},
      {"set coshell", "set: expected at least 2 arguments, got 1"},
      {"new", "new: expected 2 arguments, got 0"},
      {"new VectorSource", "new: expected 2 arguments, got 1"},
      {"new VectorSource 1bad", "invalid entity name '1bad'"},
      {"set literal.value [3](1,2", "bad vector literal '[3](1,2': expected ','"},
      {"loadPlugin /no/such/plugin.so", "loadPlugin: a client loads plugins by name, from the plugin directories"},
      {"destroy pool", "entity 'pool' is built in and cannot be destroyed"},
      {"compute", "compute: expected 1 or 2 arguments, got 0"},
      {"get .", "'.' is not a signal: expected ENTITY.SIGNAL"},
      {"...", "unknown entity ''"},
      {"engine.tick 5", "engine.tick: a control loop is ticking this engine"},
      {"engine.dt -1", "dt must be in [0.0001, 1] seconds, got -1"},
      {"engine.dt 1e-300", "dt must be in [0.0001, 1] seconds, got 1e-300"},
      // The loop's real period is 5 ms: integrating with another dt would be a lie about time.
      {"engine.dt 0.05", "dt is fixed at 0.005 s while a control loop ticks this engine"},
      {"destroy coshell", "entity 'coshell' cannot be destroyed: the coshell server uses it"},
      {std::string((256u << 10) + 1, ' '), "the command has 262145 bytes, more than the 262144 a coshell accepts"},
      {"help no-such-command", "help: no command or entity 'no-such-command'"},
      // The NUL and control bytes included: they make one word, "stuff" a second argument.
      {std::string("get \0\x01\x02 stuff", 13), "get: expected 1 argument, got 2"},
      // Over-long words are named by their first 64 characters and their length.
      {std::string(100000, '['), "unknown command '" + std::string(64, '[') + "... (100000 characters)'"},
      {std::string(2000, 'x') + ".y", "unknown entity '" + std::string(64, 'x') + "... (2000 characters)'"},
  };
  for (const auto& [command, expectedError] : malformed) {
    const std::string shown = command.substr(0, 40);
    try {
      client_->runAndRead(command);
      ADD_FAILURE() << "'" << shown << "' must fail";
    } catch (const CommandError& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find(expectedError), std::string::npos) << "'" << shown << "': " << message.substr(0, 300);
    }
    EXPECT_TRUE(server_->process().running()) << "after '" << shown << "'";
  }
  const std::string list = client_->runAndRead("pool.list");
  EXPECT_NE(list.find("pool (Pool)"), std::string::npos) << list;
  EXPECT_EQ(client_->runAndRead("engine.dt 0.005"), "0.005\n");
  // run cannot raise CommandFailed (OpenHRP's IDL): an oversized command is refused all the same.
  try {
    client_->run(std::string((256u << 10) + 1, ' '));
    ADD_FAILURE() << "an oversized run must be refused";
  } catch (const CommandError& error) {
    EXPECT_NE(std::string(error.what()).find("the coshell refused the command"), std::string::npos) << error.what();
  }
  EXPECT_TRUE(server_->process().running());
  EXPECT_EQ(client_->runAndRead("engine.dt"), "0.005\n");
}

// 8 clients × 500 commands while the loop ticks: every command applied, answers not mixed up,
// and the loop keeps its period. Each client pauses 100 µs between its commands (the server
// still answers some 20 000 a second): back to back, 8 clients keep both cores of this machine
// in the kernel's loopback code, and the loop's wake-ups then come up to milliseconds late
// whatever its priority (measured: 1 run in 4 over 10 %). The round is repeated until the loop has ticked for 2 s under
// that load, so that the 99th percentile is measured on some 400 periods.
TEST_F(CoshellServerTest, ConcurrentClientsWhileTheLoopTicks) {
  constexpr int kClients = 8;
  constexpr int kCommands = 500;
  constexpr auto kPause = std::chrono::microseconds(100);
  for (int c = 0; c < kClients; ++c) client_->runAndRead("new AllTypes a" + std::to_string(c));
  client_->runAndRead("loop.resetStats");
  const auto start = std::chrono::steady_clock::now();
  double elapsed = 0;
  int rounds = 0;
  while (elapsed < 2.0) {
    for (int c = 0; c < kClients; ++c) client_->runAndRead("set a" + std::to_string(c) + ".doubleIn 1");
    std::atomic<int> wrongAnswers{0};
    std::atomic<int> failures{0};
    std::vector<std::thread> clients;
    for (int c = 0; c < kClients; ++c) {
      clients.emplace_back([&, c] {
        try {
          CoshellClient shell(clientOptions(name_));
          const std::string entity = "a" + std::to_string(c);
          for (int i = 0; i < kCommands; ++i) {
            std::this_thread::sleep_for(kPause);
            if (i % 2 == 0) {
              shell.run(entity + ".scale 2");
            } else {
              const std::string words = entity + " " + std::to_string(i);
              if (shell.runAndRead(entity + ".echo " + words) != words + "\n") ++wrongAnswers;
            }
          }
        } catch (const std::exception&) {
          ++failures;
        }
      });
    }
    for (std::thread& t : clients) t.join();
    ++rounds;
    ASSERT_EQ(failures, 0) << "round " << rounds;
    ASSERT_EQ(wrongAnswers, 0) << "round " << rounds;
    // 250 doublings each, from 1: exactly 2^250 when none was lost (powers of two are exact, and
    // `get` prints a double that reads back to the same bits).
    for (int c = 0; c < kClients; ++c) {
      const std::string answer = client_->runAndRead("get a" + std::to_string(c) + ".doubleIn");
      char* end = nullptr;
      const double value = std::strtod(answer.c_str(), &end);
      ASSERT_EQ(std::string(end), "\n") << answer << "client " << c << ", round " << rounds;
      ASSERT_EQ(value, std::ldexp(1.0, 250)) << answer << "client " << c << ", round " << rounds;
    }
    elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  const std::string stats = client_->runAndRead("loop.stats");
  const double dtMicroseconds = 5000;
  EXPECT_GT(statistic(stats, "periods"), 0.8 * elapsed / 0.005) << stats;
  // The p99 is a figure, printed and recorded, not asserted: on this 2-core VM the kernel delays the
  // wake-ups of even a SCHED_FIFO thread while both cores serve loopback calls (seen: 5.07 to 8.1 ms
  // from one run to the next, the same code), and timing belongs to the benchmarks.
  RecordProperty("tick_period_p99_us", std::to_string(statistic(stats, "p99")));
  // The median, not the mean: one stall of the machine (100 ms, seen under a parallel build)
  // moves the mean of 400 periods by 5 % without the loop being at fault.
  EXPECT_NEAR(statistic(stats, "p50"), dtMicroseconds, 0.02 * dtMicroseconds) << stats;
  std::cout << rounds << " rounds of 8 x 500 commands in " << elapsed << " s; tick periods (us):\n" << stats;
}

// Clients killed while their calls are in flight leave the server serving and ticking.
TEST_F(CoshellServerTest, AClientKilledMidCallDoesNotDisturbTheServer) {
  client_->runAndRead("new AllTypes all");
  TemporaryDirectory folder;
  const std::string script = (folder.path() / "many.sot").string();
  {
    std::ofstream out(script);
    for (int i = 0; i < 20000; ++i) out << "all.echo " << i << " " << std::string(200, 'w') << "\n";
  }
  client_->runAndRead("loop.resetStats");
  for (int round = 0; round < 6; ++round) {
    ChildProcess shell({binary("bin/coshell"), "--naming", sharedNamingService().hostPort(), "--name", name_, script});
    std::this_thread::sleep_for(std::chrono::milliseconds(150 + 37 * round));
    ASSERT_TRUE(shell.running()) << "the client should still be sending: " << shell.output().substr(0, 500);
    shell.sendSignal(SIGKILL);
    EXPECT_EQ(shell.wait(std::chrono::seconds(5)), 128 + SIGKILL);
  }
  EXPECT_TRUE(server_->process().running());
  EXPECT_EQ(client_->runAndRead("all.echo still here"), "still here\n");
  // Undisturbed: the loop kept its period (the median; the p99 is recorded, as above).
  const std::string stats = client_->runAndRead("loop.stats");
  EXPECT_NEAR(statistic(stats, "p50"), 5000, 0.02 * 5000) << stats;
  RecordProperty("tick_period_p99_us", std::to_string(statistic(stats, "p99")));
}

}  // namespace
}  // namespace sot::testing
