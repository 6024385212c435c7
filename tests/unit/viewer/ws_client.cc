#include "ws_client.hh"

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <stdexcept>

namespace sot::viewer::testing {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;

HttpAnswer httpRequest(std::uint16_t port, const std::string& method, const std::string& target) {
  net::io_context io;
  beast::tcp_stream stream(io);
  stream.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
  http::request<http::string_body> request{http::string_to_verb(method), target, 11};
  request.set(http::field::host, "127.0.0.1");
  http::write(stream, request);
  beast::flat_buffer buffer;
  http::response_parser<http::string_body> parser;
  parser.body_limit(64 * 1024 * 1024);
  if (method == "HEAD") parser.skip(true);
  http::read(stream, buffer, parser);
  const auto& response = parser.get();
  HttpAnswer answer;
  answer.status = static_cast<int>(response.result_int());
  answer.contentType = std::string(response[http::field::content_type]);
  answer.body = response.body();
  return answer;
}

struct WsClient::Impl {
  net::io_context io;
  websocket::stream<beast::tcp_stream> ws{io};
  beast::flat_buffer buffer;
};

WsClient::WsClient(std::uint16_t port, const std::string& target, const std::string& origin)
    : impl_(std::make_unique<Impl>()) {
  beast::get_lowest_layer(impl_->ws).connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
  if (!origin.empty()) {
    impl_->ws.set_option(websocket::stream_base::decorator(
        [origin](websocket::request_type& request) { request.set(http::field::origin, origin); }));
  }
  impl_->ws.handshake("127.0.0.1:" + std::to_string(port), target);
}

WsClient::~WsClient() {
  beast::error_code ignored;
  beast::get_lowest_layer(impl_->ws).socket().close(ignored);
}

void WsClient::send(const std::string& text) {
  impl_->ws.text(true);
  impl_->ws.write(net::buffer(text));
}

std::optional<WsMessage> WsClient::receive(std::chrono::milliseconds timeout) {
  std::optional<WsMessage> message;
  bool failed = false;
  impl_->buffer.consume(impl_->buffer.size());
  impl_->ws.async_read(impl_->buffer, [&](beast::error_code error, std::size_t) {
    if (error) {
      failed = true;
      return;
    }
    message = WsMessage{impl_->ws.got_binary(), beast::buffers_to_string(impl_->buffer.data())};
  });
  impl_->io.restart();
  impl_->io.run_for(timeout);
  if (!message && !failed) {
    // Timed out: cancel the read and let it finish before the next one.
    beast::get_lowest_layer(impl_->ws).cancel();
    impl_->io.restart();
    impl_->io.run();
  }
  return message;
}

std::optional<std::string> WsClient::receiveFirst(const std::function<bool(const WsMessage&)>& wanted,
                                                  std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    const std::optional<WsMessage> message = receive(left);
    if (!message) return std::nullopt;
    if (wanted(*message)) return message->data;
  }
  return std::nullopt;
}

std::optional<std::string> WsClient::receiveText(const std::string& type, std::chrono::milliseconds timeout) {
  const std::string marker = "\"type\":\"" + type + "\"";
  return receiveFirst(
      [&](const WsMessage& message) { return !message.binary && message.data.find(marker) != std::string::npos; },
      timeout);
}

std::optional<std::string> WsClient::receiveFrame(std::chrono::milliseconds timeout) {
  return receiveFirst([](const WsMessage& message) { return message.binary; }, timeout);
}

}  // namespace sot::viewer::testing
