#include <sot/viewer/frame.hh>
#include <sot/viewer/replay_source.hh>

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "ws_client.hh"

namespace sot::viewer {
namespace {

namespace fs = std::filesystem;

// A recording as sot-simulator --log writes one: two joints, the four sensors, one person; then
// the tracer's CSV.
std::string traceText(int rows) {
  std::string text = "time,base_x,base_y,base_z,base_roll,base_pitch,base_yaw,J0,J1";
  for (const char* sensor : kForceSensorNames) {
    for (const char* axis : {"fx", "fy", "fz", "tx", "ty", "tz"}) text += std::string(",") + sensor + "_" + axis;
  }
  text += ",solver_residual,solver_complementarity,solver_factorisations,solver_unconverged";
  text += ",person_RARM_FORCE_SENSOR_holding";
  for (const char* point : {"hand", "held", "force"}) {
    for (const char* axis : {"x", "y", "z"}) text += std::string(",person_RARM_FORCE_SENSOR_") + point + "_" + axis;
  }
  text += "\n";
  for (int r = 0; r < rows; ++r) {
    const double t = 0.005 * r;
    text += std::to_string(t) + ",0.01," + std::to_string(r) + ",0.65,0,0,0," + std::to_string(0.001 * r) + ",-0.5";
    for (int k = 0; k < 24; ++k) text += "," + std::to_string(k);
    text += ",0,0,1,0";
    text += std::string(r >= 100 ? ",1" : ",0") + ",1,2,3,4,5,6,7,8,9\n";
  }
  return text;
}

class ReplaySourceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sot-replay-test-" + std::to_string(::getpid()));
    fs::create_directories(dir_ / "web");
    std::ofstream(dir_ / "web/index.html") << "page";
    std::ofstream(dir_ / "trace.csv") << traceText(2001);  // 10 s
    std::ofstream signals(dir_ / "signals.csv");
    signals << "time,com_0,com_1,com_2,rleg_0_0,rleg_0_1,rleg_1_0,rleg_1_1,inprocess_0\n";
    for (int r = 1; r <= 2000; ++r) {
      signals << 0.005 * r << "," << 0.001 * r << ",0,0.8,1,0,0,1," << (r < 1000 ? 1 : 0) << "\n";
    }
  }
  void TearDown() override { fs::remove_all(dir_); }

  ReplayOptions options(bool withSignals = true) const {
    return {(dir_ / "trace.csv").string(), withSignals ? (dir_ / "signals.csv").string() : std::string(), 50};
  }
  fs::path dir_;
};

TEST_F(ReplaySourceTest, ReadsTheRecordingAndNamesItsSignals) {
  const ReplaySource replay(options());
  EXPECT_NEAR(replay.duration(), 10.0, 1e-9);
  // com is dyn.com and zmpref pg.zmpref, as the case-study script traces them; the others keep
  // the tracer's names.
  EXPECT_EQ(replay.signalNames(), (std::vector<std::string>{"dyn.com", "rleg", "inprocess"}));
}

TEST_F(ReplaySourceTest, PlaysPausesAndSeeks) {
  ReplaySource replay(options());
  WebServer server("127.0.0.1:0", WebRoots{dir_ / "web", dir_, dir_},
                   [&](const ClientMessage& message, const WebServer::Reply& reply) { replay.handle(message, reply); });
  std::jthread player([&](const std::stop_token& stop) { replay.run(stop, server); });
  testing::WsClient page(server.port());
  const auto hello = page.receiveText("hello");
  ASSERT_TRUE(hello);
  EXPECT_NE(hello->find(R"("mode":"replay","joints":["J0","J1"],"duration":10)"), std::string::npos) << *hello;
  const auto signals = page.receiveText("signals");
  ASSERT_TRUE(signals);
  EXPECT_NE(signals->find(R"("names":["dyn.com"])"), std::string::npos) << *signals;

  page.send(R"({"type":"pause"})");
  page.send(R"({"type":"seek","time":5})");
  // Frames of the time sought, once the pause and the seek are taken.
  RobotFrame frame;
  for (int tries = 0; tries < 100; ++tries) {
    const auto bytes = page.receiveFrame();
    ASSERT_TRUE(bytes);
    frame = decodeFrame(*bytes, 2, {"dyn.com"});
    if (std::abs(frame.time - 5.0) < 1e-9) break;
  }
  EXPECT_NEAR(frame.time, 5.0, 1e-9);
  EXPECT_NEAR(frame.joints[0], 1.0, 1e-9);  // row 1000
  EXPECT_EQ(frame.waist[1], 1000.0);
  EXPECT_EQ(frame.realTimeFactor, 0.0);  // paused
  EXPECT_EQ(frame.wrenches[23], 23.0);
  ASSERT_EQ(frame.persons.size(), 1u);
  EXPECT_TRUE(frame.persons[0].holding);
  EXPECT_EQ(frame.persons[0].force[2], 9.0);
  ASSERT_EQ(frame.signals.size(), 1u);
  EXPECT_EQ(frame.signals[0].value, (std::vector<double>{1.0, 0.0, 0.8}));

  // Back to 0.2 s: before the person took hold, and before the tracer's first row.
  page.send(R"({"type":"seek","time":0.2})");
  for (int tries = 0; tries < 100 && std::abs(frame.time - 0.2) > 1e-9; ++tries) {
    const auto bytes = page.receiveFrame();
    ASSERT_TRUE(bytes);
    frame = decodeFrame(*bytes, 2, {"dyn.com"});
  }
  EXPECT_NEAR(frame.joints[0], 0.04, 1e-9);
  EXPECT_FALSE(frame.persons[0].holding);

  page.send(R"({"type":"speed","value":4})");
  page.send(R"({"type":"play"})");
  const auto playing = page.receiveText("replay");
  ASSERT_TRUE(playing);
  double later = frame.time;
  for (int tries = 0; tries < 20; ++tries) {
    const auto bytes = page.receiveFrame();
    ASSERT_TRUE(bytes);
    later = decodeFrame(*bytes, 2, {"dyn.com"}).time;
  }
  EXPECT_GT(later, 0.5);  // 20 frames at 50 Hz, four times real time: about 1.6 s on
}

TEST_F(ReplaySourceTest, BadRequestsAreAnsweredAndChangeNothing) {
  ReplaySource replay(options());
  std::vector<std::string> replies;
  const WebServer::Reply collect = [&](std::string json) { replies.push_back(std::move(json)); };
  replay.handle({.type = "speed", .signal = {}, .value = 100}, collect);
  replay.handle({.type = "seek", .signal = {}}, collect);
  replay.handle({.type = "watch", .signal = "dyn.nothing"}, collect);
  replay.handle({.type = "jump", .signal = {}}, collect);
  ASSERT_EQ(replies.size(), 4u);
  EXPECT_NE(replies[0].find("from 0.25 to 4"), std::string::npos);
  EXPECT_NE(replies[1].find("seek"), std::string::npos);
  EXPECT_NE(replies[2].find("not in the recording (it has dyn.com, rleg, inprocess)"), std::string::npos) << replies[2];
  EXPECT_NE(replies[3].find("'jump' is not understood"), std::string::npos);
  replay.handle({.type = "watch", .signal = "rleg"}, collect);
  EXPECT_EQ(replies.size(), 4u);
}

TEST_F(ReplaySourceTest, AFaultyRecordingIsRefusedWithItsPlace) {
  const auto refusal = [&](const std::string& text) {
    std::ofstream(dir_ / "bad.csv") << text;
    try {
      ReplaySource replay({(dir_ / "bad.csv").string(), {}, 50});
    } catch (const std::runtime_error& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  std::string trace = traceText(3);
  EXPECT_NE(
      refusal(trace.substr(0, trace.size() - 2) + "x\n").find("bad.csv:4: column person_RARM_FORCE_SENSOR_force_z"),
      std::string::npos);
  EXPECT_NE(refusal("time,a\n").find("bad.csv: no rows"), std::string::npos);
  EXPECT_NE(refusal("t,a\n1,2\n").find("bad.csv:1: the first column must be 'time'"), std::string::npos);
  EXPECT_NE(refusal("time,a\n1,2\n").find("no column 'base_x'"), std::string::npos);
  EXPECT_NE(refusal(traceText(2) + "0,1\n").find("bad.csv:4: 2 values for"), std::string::npos);
  EXPECT_THROW(ReplaySource({(dir_ / "missing.csv").string(), {}, 50}), std::runtime_error);
}

}  // namespace
}  // namespace sot::viewer
