#include <sot/viewer/web_server.hh>

#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <thread>

#include "ws_client.hh"

namespace sot::viewer {
namespace {

namespace fs = std::filesystem;
using testing::httpRequest;
using testing::WsClient;

void writeFile(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

class WebServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("sot-viewer-test-" + std::to_string(::getpid()));
    writeFile(root_ / "web/index.html", "<html>page</html>");
    writeFile(root_ / "web/viewer.js", "export {};");
    writeFile(root_ / "node_modules/three/build/three.module.js", "three");
    writeFile(root_ / "node_modules/secret/index.js", "not served");
    writeFile(root_ / "model/hrp2.urdf", "<robot/>");
    writeFile(root_ / "secret.txt", "outside every root");
    server_ =
        std::make_unique<WebServer>("127.0.0.1:0", WebRoots{root_ / "web", root_ / "node_modules", root_ / "model"},
                                    [this](const ClientMessage& message, const WebServer::Reply& reply) {
                                      ++handled_;
                                      reply(R"({"type":"echo","signal":")" + message.signal + "\"}");
                                    });
  }
  void TearDown() override {
    server_.reset();
    fs::remove_all(root_);
  }

  fs::path root_;
  std::atomic<int> handled_{0};
  std::unique_ptr<WebServer> server_;
};

TEST_F(WebServerTest, ServesThePageItsModulesAndTheModel) {
  EXPECT_EQ(server_->url(), "http://127.0.0.1:" + std::to_string(server_->port()) + "/");
  const auto page = httpRequest(server_->port(), "GET", "/");
  EXPECT_EQ(page.status, 200);
  EXPECT_EQ(page.body, "<html>page</html>");
  EXPECT_EQ(page.contentType, "text/html; charset=utf-8");
  const auto script = httpRequest(server_->port(), "GET", "/web/viewer.js?v=2");
  EXPECT_EQ(script.body, "export {};");
  EXPECT_EQ(script.contentType, "text/javascript; charset=utf-8");
  EXPECT_EQ(httpRequest(server_->port(), "GET", "/vendor/three/build/three.module.js").body, "three");
  const auto model = httpRequest(server_->port(), "GET", "/model/hrp2.urdf");
  EXPECT_EQ(model.body, "<robot/>");
  EXPECT_EQ(model.contentType, "application/xml");
  const auto head = httpRequest(server_->port(), "HEAD", "/model/hrp2.urdf");
  EXPECT_EQ(head.status, 200);
  EXPECT_TRUE(head.body.empty());
}

TEST_F(WebServerTest, NothingOutsideItsRootsIsServed) {
  for (const char* target :
       {"/web/../secret.txt", "/model/../secret.txt", "/vendor/secret/index.js", "/vendor/three/../secret/index.js",
        "/web/%2e%2e/secret.txt", "/secret.txt", "/web//viewer.js", "/web/missing.js", "/web/", "/model"}) {
    const auto answer = httpRequest(server_->port(), "GET", target);
    EXPECT_EQ(answer.status, 404) << target;
    EXPECT_EQ(answer.body.find("outside"), std::string::npos) << target;
  }
  EXPECT_EQ(httpRequest(server_->port(), "POST", "/").status, 405);
  const auto missing = httpRequest(server_->port(), "HEAD", "/web/missing.js");
  EXPECT_EQ(missing.status, 404);
  EXPECT_TRUE(missing.body.empty());
  EXPECT_EQ(httpRequest(server_->port(), "DELETE", "/web/viewer.js").status, 405);
}

TEST_F(WebServerTest, APageGetsTheLatestOfEachMessageThenFrames) {
  server_->publishMessage("hello", R"({"type":"hello","n":1})");
  server_->publishMessage("status", R"({"type":"status","n":1})");
  server_->publishMessage("hello", R"({"type":"hello","n":2})");
  server_->publishFrame(std::string(16, 'a'));
  server_->publishFrame(std::string(16, 'b'));
  // The server publishes from its own thread: wait until it has taken all of it.
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  WsClient page(server_->port());
  auto first = page.receive();
  ASSERT_TRUE(first);
  EXPECT_FALSE(first->binary);
  EXPECT_EQ(first->data, R"({"type":"hello","n":2})");
  auto second = page.receive();
  ASSERT_TRUE(second);
  EXPECT_EQ(second->data, R"({"type":"status","n":1})");
  auto frame = page.receive();
  ASSERT_TRUE(frame);
  EXPECT_TRUE(frame->binary);
  EXPECT_EQ(frame->data, std::string(16, 'b'));
  EXPECT_LT(std::chrono::steady_clock::now(), until);
  while (server_->pages() != 1 && std::chrono::steady_clock::now() < until) std::this_thread::yield();
  EXPECT_EQ(server_->pages(), 1);

  server_->publishFrame(std::string(8, 'c'));
  const auto next = page.receiveFrame();
  ASSERT_TRUE(next);
  EXPECT_EQ(*next, std::string(8, 'c'));
}

TEST_F(WebServerTest, MessagesGoToTheHandlerAndItsReplyToTheirPageOnly) {
  WsClient page(server_->port()), other(server_->port());
  page.send(R"({"type":"watch","signal":"dyn.com"})");
  const auto reply = page.receiveText("echo");
  ASSERT_TRUE(reply);
  EXPECT_EQ(*reply, R"({"type":"echo","signal":"dyn.com"})");
  EXPECT_EQ(handled_.load(), 1);
  EXPECT_FALSE(other.receive(std::chrono::milliseconds(300)));
}

TEST_F(WebServerTest, ABrokenMessageGetsAnErrorAndThePageStays) {
  WsClient page(server_->port());
  page.send("{\"type\":");
  const auto error = page.receiveText("error");
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("expected a value"), std::string::npos) << *error;
  page.send(std::string(5000, '{'));
  // Longer than a page's message may be: the server closes that page, and serves the next.
  page.receive(std::chrono::milliseconds(500));
  EXPECT_EQ(handled_.load(), 0);
  WsClient next(server_->port());
  next.send(R"({"type":"watch","signal":"a.b"})");
  EXPECT_TRUE(next.receiveText("echo"));
}

// A page of another site, open in the same browser, may not watch the robot.
TEST_F(WebServerTest, OnlyThisViewersPagesOpenTheWebSocket) {
  const std::string self = "http://127.0.0.1:" + std::to_string(server_->port());
  EXPECT_NO_THROW(WsClient(server_->port(), "/ws", self));
  EXPECT_THROW(WsClient(server_->port(), "/ws", "http://evil.example"), std::exception);
  EXPECT_THROW(WsClient(server_->port(), "/ws", self + ".evil.example"), std::exception);
}

TEST_F(WebServerTest, AnAddressInUseOrMalformedIsAClearError) {
  const std::string taken = "127.0.0.1:" + std::to_string(server_->port());
  try {
    WebServer second(taken, WebRoots{root_ / "web", root_, root_},
                     [](const ClientMessage&, const WebServer::Reply&) {});
    FAIL() << "bound twice";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("cannot listen on " + taken), std::string::npos) << error.what();
  }
  EXPECT_THROW(parseListenAddress("8080"), std::invalid_argument);
  EXPECT_THROW(parseListenAddress("127.0.0.1:99999"), std::invalid_argument);
  EXPECT_THROW(parseListenAddress("127.0.0.1:"), std::invalid_argument);
  EXPECT_EQ(parseListenAddress("10.0.0.1:80").address, "10.0.0.1");
}

}  // namespace
}  // namespace sot::viewer
