// A browser's side of the viewer's protocol for the tests: HTTP GETs and a WebSocket, each call
// giving up after a timeout rather than hanging the test.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace sot::viewer::testing {

struct HttpAnswer {
  int status = 0;
  std::string contentType, body;
};
HttpAnswer httpRequest(std::uint16_t port, const std::string& method, const std::string& target);

struct WsMessage {
  bool binary = false;
  std::string data;
};

class WsClient {
 public:
  // `origin`: the Origin header a browser would send (none when empty). Throws when refused.
  explicit WsClient(std::uint16_t port, const std::string& target = "/ws", const std::string& origin = "");
  ~WsClient();
  void send(const std::string& text);
  // The next message, or nothing after `timeout`.
  std::optional<WsMessage> receive(std::chrono::milliseconds timeout = std::chrono::milliseconds(5000));
  // The next text message whose JSON has "type":"<type>", skipping the rest.
  std::optional<std::string> receiveText(const std::string& type,
                                         std::chrono::milliseconds timeout = std::chrono::milliseconds(5000));
  // The next binary message, skipping text ones.
  std::optional<std::string> receiveFrame(std::chrono::milliseconds timeout = std::chrono::milliseconds(5000));

 private:
  // The data of the next message `wanted` accepts, skipping the others; nothing after `timeout`.
  std::optional<std::string> receiveFirst(const std::function<bool(const WsMessage&)>& wanted,
                                          std::chrono::milliseconds timeout);

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sot::viewer::testing
