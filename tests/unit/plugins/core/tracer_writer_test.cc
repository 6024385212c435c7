// TracerWriter alone: a dump is its header then the ring's rows as CSV, dumps are written in turn,
// rows the ring came round onto before the dump reached them are left out and counted, and a
// dump that fails says so.
#include <sot/core/tools/tracer_ring.hh>
#include <sot/core/tools/tracer_writer.hh>
#include <sot/graph/types.hh>

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>
#include <unistd.h>

namespace sot::core::test {
namespace {

using namespace std::chrono_literals;

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Row k as these tests push it: (k, 2k, 3k), written "k,2k,3k".
void pushRow(TracerRing& ring, long k) {
  const double values[] = {static_cast<double>(k), static_cast<double>(2 * k), static_cast<double>(3 * k)};
  ring.push(values);
}
std::string lineOfRow(long k) {
  return std::to_string(k) + "," + std::to_string(2 * k) + "," + std::to_string(3 * k) + "\n";
}
std::shared_ptr<TracerRing> ringOfRows(long count) {
  auto ring = std::make_shared<TracerRing>(3, count);
  for (long k = 0; k < count; ++k) pushRow(*ring, k);
  return ring;
}

// A dump that cannot end until drain(): into a FIFO whose pipe holds far less than the dump, so
// that the dump's thread blocks, and the dumps queued after it wait.
class BlockedDump {
 public:
  static constexpr long kRows = 5000;  // some 100 KB of CSV

  BlockedDump(TracerWriter& writer, const std::string& path) {
    if (mkfifo(path.c_str(), 0600) != 0) throw std::runtime_error("cannot make the FIFO " + path);
    reader_ = open(path.c_str(), O_RDONLY | O_NONBLOCK);  // so that the writer's open does not wait
    if (reader_ < 0) throw std::runtime_error("cannot open the FIFO " + path);
    fcntl(reader_, F_SETPIPE_SZ, 4096);
    writer.queue(path, "time,a,b", ringOfRows(kRows));
  }
  // Drained whatever the test asserted, so that the writer's destruction does not wait forever.
  ~BlockedDump() {
    drain();
    close(reader_);
  }
  // Reads the FIFO until the dump closes it; returns what the dump wrote.
  std::string drain() {
    fcntl(reader_, F_SETFL, 0);
    std::string text;
    char chunk[65536];
    for (ssize_t n; (n = read(reader_, chunk, sizeof chunk)) > 0;) text.append(chunk, static_cast<size_t>(n));
    return text;
  }

 private:
  int reader_ = -1;
};

class TracerWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory = std::filesystem::temp_directory_path() / ("sot_tracer_writer_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(directory);
  }
  void TearDown() override { std::filesystem::remove_all(directory); }
  std::string path(const std::string& name) const { return (directory / name).string(); }

  std::filesystem::path directory;
  TracerWriter writer{"tracer"};
};

TEST_F(TracerWriterTest, WritesTheHeaderThenTheRowsTheRingKeepsOldestFirst) {
  auto ring = std::make_shared<TracerRing>(3, 4);
  for (long k = 0; k < 6; ++k) {
    const double values[] = {static_cast<double>(k), k / 4.0, k / 10.0};
    ring->push(values);
  }
  writer.queue(path("rows.csv"), "time,a,b", ring);
  EXPECT_EQ(writer.wait(), "4 rows written to " + path("rows.csv") + "\n");
  // Every digit a double needs to be read back as itself.
  EXPECT_EQ(readFile(path("rows.csv")),
            "time,a,b\n"
            "2,0.5,0.20000000000000001\n"
            "3,0.75,0.29999999999999999\n"
            "4,1,0.40000000000000002\n"
            "5,1.25,0.5\n");
  EXPECT_EQ(writer.wait(), "no dump under way\n");

  writer.queue(path("no-ring.csv"), "time", nullptr);
  EXPECT_EQ(writer.wait(), "0 rows written to " + path("no-ring.csv") + "\n");
  EXPECT_EQ(readFile(path("no-ring.csv")), "time\n");
}

TEST_F(TracerWriterTest, ADumpIsWrittenOnlyOnceTheDumpBeforeItIsDone) {
  const std::string later = path("later.csv");
  std::ofstream(later) << "what was there\n";
  BlockedDump blocked(writer, path("blocked.fifo"));
  writer.queue(later, "time,a,b", ringOfRows(3));
  std::this_thread::sleep_for(200ms);
  EXPECT_EQ(readFile(later), "what was there\n");  // neither emptied nor written yet

  const std::string blockedText = blocked.drain();
  EXPECT_EQ(std::count(blockedText.begin(), blockedText.end(), '\n'), BlockedDump::kRows + 1);
  EXPECT_EQ(writer.wait(), std::to_string(BlockedDump::kRows) + " rows written to " + path("blocked.fifo") +
                               "\n3 rows written to " + later + "\n");
  EXPECT_EQ(readFile(later), "time,a,b\n" + lineOfRow(0) + lineOfRow(1) + lineOfRow(2));
}

// The dump of rows 0 to 9 waits behind a blocked one while rows 10 to 13 are pushed onto rows 0 to 3.
TEST_F(TracerWriterTest, ADumpTheRingCameRoundOntoLeavesThoseRowsOutAndSaysHowMany) {
  const auto ring = ringOfRows(10);
  BlockedDump blocked(writer, path("blocked.fifo"));
  writer.queue(path("overtaken.csv"), "time,a,b", ring);
  for (long k = 10; k < 14; ++k) pushRow(*ring, k);
  blocked.drain();
  EXPECT_EQ(writer.wait(), std::to_string(BlockedDump::kRows) + " rows written to " + path("blocked.fifo") +
                               "\n6 rows written to " + path("overtaken.csv") +
                               "\n4 rows left out: the ring buffer came round onto them before they were written "
                               "(a larger bufferSize, or a dump sooner, keeps them)\n");
  std::string expected = "time,a,b\n";
  for (long k = 4; k < 10; ++k) expected += lineOfRow(k);
  EXPECT_EQ(readFile(path("overtaken.csv")), expected);
}

// /dev/full takes no byte: the dump fails, and the one after it is still written.
TEST_F(TracerWriterTest, AFailedDumpIsReportedWithTheOthers) {
  if (access("/dev/full", W_OK) != 0) GTEST_SKIP() << "no /dev/full to write to";
  writer.queue("/dev/full", "time,a,b", ringOfRows(3));
  writer.queue(path("after.csv"), "time,a,b", ringOfRows(3));
  try {
    writer.wait();
    FAIL() << "wait did not report the failed dump";
  } catch (const graph::GraphError& e) {
    EXPECT_EQ(std::string(e.what()),
              "tracer.dump: writing '/dev/full' failed\n3 rows written to " + path("after.csv") + "\n");
  }
  EXPECT_EQ(writer.wait(), "no dump under way\n");
  EXPECT_EQ(readFile(path("after.csv")), "time,a,b\n" + lineOfRow(0) + lineOfRow(1) + lineOfRow(2));
}

TEST_F(TracerWriterTest, AFileThatCannotBeOpenedIsAnErrorOfQueue) {
  try {
    writer.queue("/nonexistent-folder/t.csv", "time", nullptr);
    FAIL() << "queue did not throw";
  } catch (const graph::GraphError& e) {
    EXPECT_EQ(std::string(e.what()),
              "tracer.dump: cannot write '/nonexistent-folder/t.csv': No such file or directory");
  }
  EXPECT_EQ(writer.wait(), "no dump under way\n");
}

}  // namespace
}  // namespace sot::core::test
