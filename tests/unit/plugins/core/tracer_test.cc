// The Tracer's dump while recording goes on: written from the ring buffer by a thread of its own,
// never waited for by the commands of the control loop, and honest about rows the ring came
// round onto before they were written.
#include <sot/core/tools/tracer.hh>
#include <sot/graph/engine.hh>

#include <gtest/gtest.h>
#include <sys/ioctl.h>
#include <sys/stat.h>

#include <chrono>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <future>
#include <sstream>
#include <thread>
#include <unistd.h>

namespace sot::core::test {
namespace {

using namespace std::chrono_literals;

std::vector<std::vector<double>> parseCsvRows(const std::string& text) {
  std::vector<std::vector<double>> rows;
  std::istringstream lines(text);
  std::string line;
  std::getline(lines, line);  // the header
  while (std::getline(lines, line)) {
    std::vector<double> cells;
    std::istringstream cellsOf(line);
    for (std::string cell; std::getline(cellsOf, cell, ',');) cells.push_back(std::stod(cell));
    rows.push_back(cells);
  }
  return rows;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class TracerDumpTest : public ::testing::Test {
 protected:
  void SetUp() override {
    engine.plugins().load("sot-core");
    engine.pool().create("Add", "v");
    engine.pool().signal("v.sin1").assign(graph::Value(graph::Vector(graph::Vector::Zero(4))));
    engine.pool().signal("v.sin2").assign(graph::Value(graph::Vector(graph::Vector::Zero(4))));
    tracer = &dynamic_cast<Tracer&>(engine.pool().create("Tracer", "tracer"));
    tracer->runCommand("add", std::vector<std::string>{"v.sout", "v"});
    directory = std::filesystem::temp_directory_path() / ("sot_tracer_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(directory);
  }
  void TearDown() override { std::filesystem::remove_all(directory); }

  // One tick with v = (k, -k, 2k, 3k) for the tick's number k, so that a row can be checked alone.
  void tick() {
    const long k = static_cast<long>(engine.time()) + 1;
    engine.pool().signal("v.sin1").assign(
        graph::Value(graph::Vector((graph::Vector(4) << k, -k, 2 * k, 3 * k).finished())));
    engine.tick();
  }
  // A row as tick() recorded it: time k·dt and v of tick k.
  void expectRowOfTick(const std::vector<double>& row, long k) const {
    ASSERT_EQ(row.size(), 5u);
    EXPECT_NEAR(row[0], static_cast<double>(k) * engine.dt(), 1e-12);
    EXPECT_EQ(row[1], k);
    EXPECT_EQ(row[2], -k);
    EXPECT_EQ(row[3], 2 * k);
    EXPECT_EQ(row[4], 3 * k);
  }
  std::string path(const std::string& name) const { return (directory / name).string(); }

  graph::Engine engine;
  Tracer* tracer = nullptr;
  std::filesystem::path directory;
};

TEST_F(TracerDumpTest, ADumpWritesTheRowsOfItsMomentWhileRecordingGoesOn) {
  tracer->runCommand("start", {});
  for (int i = 0; i < 1000; ++i) tick();
  EXPECT_NE(tracer->runCommand("dump", std::vector<std::string>{path("first.csv")}).find("writing 1000 rows"),
            std::string::npos);
  for (int i = 0; i < 500; ++i) tick();
  // A second dump asked while the first may still be written: written after it, with its own rows.
  tracer->runCommand("dump", std::vector<std::string>{path("second.csv")});
  EXPECT_EQ(tracer->runCommand("wait", {}),
            "1000 rows written to " + path("first.csv") + "\n1500 rows written to " + path("second.csv") + "\n");

  const auto first = parseCsvRows(readFile(path("first.csv")));
  ASSERT_EQ(first.size(), 1000u);
  for (long k = 1; k <= 1000; ++k) expectRowOfTick(first[k - 1], k);
  const auto second = parseCsvRows(readFile(path("second.csv")));
  ASSERT_EQ(second.size(), 1500u);  // the rows are kept by a dump
  for (long k = 1; k <= 1500; ++k) expectRowOfTick(second[k - 1], k);
  EXPECT_EQ(tracer->rowCount(), 1500);
}

// Two dumps to one file, the second asked while the first may be writing it: the file ends up
// the second's, whole (it is emptied only once the first is done).
// Its ring is allocated by the start command, between two ticks: bounded, with the reason given.
TEST_F(TracerDumpTest, ARingTooLargeForTheControllersMemoryIsRefusedAtStart) {
  tracer->runCommand("bufferSize", std::vector<std::string>{"100000000"});
  try {
    tracer->runCommand("start", {});
    ADD_FAILURE() << "a 3.7 GiB ring was allocated";
  } catch (const graph::GraphError& error) {
    EXPECT_STREQ(error.what(),
                 "tracer.start: 100000000 rows of 5 values would take 3814 MiB, more than the 256 MiB a tracer may "
                 "hold: a smaller bufferSize, or dumps sooner");
  }
  EXPECT_EQ(tracer->rowCount(), 0);
  tracer->runCommand("bufferSize", std::vector<std::string>{"1000"});
  tracer->runCommand("start", {});
  tick();
  EXPECT_EQ(tracer->rowCount(), 1);
}

TEST_F(TracerDumpTest, ASecondDumpToTheSameFileReplacesTheFirstWhole) {
  tracer->runCommand("start", {});
  for (int i = 0; i < 3000; ++i) tick();
  tracer->runCommand("dump", std::vector<std::string>{path("same.csv")});
  tracer->runCommand("clear", {});
  tracer->runCommand("add", std::vector<std::string>{"v.sout", "v"});
  tracer->runCommand("start", {});
  for (int i = 0; i < 10; ++i) tick();
  tracer->runCommand("dump", std::vector<std::string>{path("same.csv")});
  tracer->runCommand("wait", {});
  const std::string text = readFile(path("same.csv"));
  EXPECT_EQ(text.find('\0'), std::string::npos);
  const auto rows = parseCsvRows(text);
  ASSERT_EQ(rows.size(), 10u);
  for (long k = 0; k < 10; ++k) expectRowOfTick(rows[static_cast<std::size_t>(k)], 3001 + k);
}

// The file is a FIFO that the test stops reading: the writer blocks with the ring's rows half
// written, and the ring comes round onto the rest.
TEST_F(TracerDumpTest, AWriterOvertakenByTheRingLeavesOutTheOverwrittenRowsAndSaysSo) {
  const std::string fifo = path("slow.fifo");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const int reader = open(fifo.c_str(), O_RDONLY | O_NONBLOCK);  // so that the dump's open does not wait
  ASSERT_GE(reader, 0);
  // 64 KB whatever the system's default: far less than the ~160 KB of the rows.
  fcntl(reader, F_SETPIPE_SZ, 65536);
  const int capacity = fcntl(reader, F_GETPIPE_SZ);
  ASSERT_GT(capacity, 0);
  ASSERT_LE(capacity, 65536);
  tracer->runCommand("bufferSize", std::vector<std::string>{"4000"});
  tracer->runCommand("start", {});
  for (int i = 0; i < 4000; ++i) tick();
  tracer->runCommand("dump", std::vector<std::string>{fifo});

  // Until the pipe is full (to within the writer's last buffer) and stays so: the writer is blocked.
  int queued = 0, before = -1;
  // The writer runs at idle priority: under a loaded machine it may take a while.
  for (auto deadline = std::chrono::steady_clock::now() + 60s;
       (queued < capacity - 8192 || queued != before) && std::chrono::steady_clock::now() < deadline;) {
    before = queued;
    std::this_thread::sleep_for(100ms);
    ioctl(reader, FIONREAD, &queued);
  }
  ASSERT_GE(queued, capacity - 8192);

  // The loop's commands do not wait for the blocked writer.
  auto commands = std::async(std::launch::async, [&] {
    tracer->runCommand("dump", std::vector<std::string>{path("queued.csv")});
    for (int i = 0; i < 4000; ++i) tick();  // every row of both dumps overwritten
    tracer->runCommand("stop", {});
    tracer->runCommand("start", {});
  });
  ASSERT_EQ(commands.wait_for(20s), std::future_status::ready) << "a command waited for the dump";
  commands.get();

  std::string text;
  fcntl(reader, F_SETFL, 0);  // blocking from here: read until the writer closes the file
  char chunk[65536];
  for (ssize_t n; (n = read(reader, chunk, sizeof chunk)) > 0;) text.append(chunk, static_cast<size_t>(n));
  close(reader);
  const std::string report = tracer->runCommand("wait", {});

  const auto rows = parseCsvRows(text);
  ASSERT_GT(rows.size(), 0u);
  ASSERT_LT(rows.size(), 4000u);
  for (size_t k = 1; k <= rows.size(); ++k)
    expectRowOfTick(rows[k - 1], static_cast<long>(k));  // none from the next round
  const long lost = 4000 - static_cast<long>(rows.size());
  EXPECT_NE(report.find(std::to_string(rows.size()) + " rows written to " + fifo + "\n" + std::to_string(lost) +
                        " rows left out: the ring buffer came round onto them"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("0 rows written to " + path("queued.csv") + "\n4000 rows left out"), std::string::npos)
      << report;
  EXPECT_EQ(parseCsvRows(readFile(path("queued.csv"))).size(), 0u);
}

// Stopped, cleared and destroyed while a dump is written: the file is still whole, written on
// after the tracer is gone.
TEST_F(TracerDumpTest, ClearAndDestroyLeaveADumpUnderWayWhole) {
  tracer->runCommand("start", {});
  for (int i = 0; i < 3000; ++i) tick();
  tracer->runCommand("dump", std::vector<std::string>{path("whole.csv")});
  tracer->runCommand("clear", {});
  EXPECT_EQ(tracer->rowCount(), 0);
  engine.pool().destroy("tracer");
  // Until the last line is whole: the dump goes on on its own thread.
  std::vector<std::vector<double>> rows;
  for (auto deadline = std::chrono::steady_clock::now() + 60s; std::chrono::steady_clock::now() < deadline;
       std::this_thread::sleep_for(20ms)) {
    const std::string text = readFile(path("whole.csv"));
    if (!text.empty() && text.back() == '\n' && (rows = parseCsvRows(text)).size() >= 3000) break;
  }
  ASSERT_EQ(rows.size(), 3000u);
  for (long k = 1; k <= 3000; ++k) expectRowOfTick(rows[k - 1], k);
}

// A dump that cannot go on (nobody reads its FIFO) holds neither `wait` in a control loop nor
// the destruction of its tracer; the rows still arrive once they are read.
TEST_F(TracerDumpTest, TheLoopWaitsNeitherForADumpNorForTheDestructionOfItsTracer) {
  const std::string fifo = path("stuck.fifo");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const int reader = open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0);
  fcntl(reader, F_SETPIPE_SZ, 4096);
  tracer->runCommand("start", {});
  for (int i = 0; i < 3000; ++i) tick();
  tracer->runCommand("dump", std::vector<std::string>{fifo});
  auto loop = std::async(std::launch::async, [&] {
    const graph::Engine::LoopOwnership owned(engine);
    const std::string answer = tracer->runCommand("wait", {});
    engine.pool().destroy("tracer");
    return answer;
  });
  ASSERT_EQ(loop.wait_for(20s), std::future_status::ready) << "the loop waited for a dump nobody reads";
  EXPECT_EQ(loop.get(), "still writing; 'tracer.wait' again says when it is done\n");
  std::string text;
  fcntl(reader, F_SETFL, 0);
  char chunk[65536];
  for (ssize_t n; (n = read(reader, chunk, sizeof chunk)) > 0;) text.append(chunk, static_cast<size_t>(n));
  close(reader);
  EXPECT_EQ(parseCsvRows(text).size(), 3000u);
}

}  // namespace
}  // namespace sot::core::test
