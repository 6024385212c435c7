#include <sot/viewer/web_server.hh>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <atomic>
#include <charconv>
#include <deque>
#include <iostream>
#include <optional>
#include <set>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

namespace sot::viewer {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;

ListenAddress parseListenAddress(const std::string& text) {
  const std::size_t colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size())
    throw std::invalid_argument("--listen expects ADDRESS:PORT, got '" + text + "'");
  ListenAddress listen{text.substr(0, colon), 0};
  unsigned port = 0;
  const char* begin = text.data() + colon + 1;
  const char* end = text.data() + text.size();
  if (std::from_chars(begin, end, port).ptr != end || port > 65535)
    throw std::invalid_argument("--listen: '" + text.substr(colon + 1) + "' is not a port");
  listen.port = static_cast<std::uint16_t>(port);
  return listen;
}

namespace {

// Every page's messages wait in a queue of this length at most; a page that lets it fill is not
// reading, and is closed.
constexpr std::size_t kMaxQueuedMessages = 256;

using Shared = std::shared_ptr<const std::string>;

const char* contentType(const std::filesystem::path& path) {
  const std::string extension = path.extension().string();
  if (extension == ".html") return "text/html; charset=utf-8";
  if (extension == ".js" || extension == ".mjs") return "text/javascript; charset=utf-8";
  if (extension == ".css") return "text/css; charset=utf-8";
  if (extension == ".json" || extension == ".map") return "application/json";
  if (extension == ".svg") return "image/svg+xml";
  if (extension == ".png") return "image/png";
  if (extension == ".urdf" || extension == ".xml") return "application/xml";
  return "application/octet-stream";
}

// The file a request's target names under the roots, or nothing: only known prefixes, and no
// segment that could leave its root.
std::optional<std::filesystem::path> resolveTarget(std::string_view target, const WebRoots& roots) {
  target = target.substr(0, target.find('?'));
  if (target == "/" || target == "/index.html") return roots.web / "index.html";
  const auto under = [](const std::filesystem::path& root,
                        std::string_view rest) -> std::optional<std::filesystem::path> {
    std::filesystem::path path = root;
    std::size_t start = 0;
    while (start <= rest.size()) {
      const std::size_t slash = std::min(rest.find('/', start), rest.size());
      const std::string_view segment = rest.substr(start, slash - start);
      if (segment.empty() || segment == "." || segment == ".." ||
          segment.find_first_of(std::string_view("\\%\0", 3)) != std::string_view::npos)
        return std::nullopt;
      path /= std::string(segment);
      start = slash + 1;
    }
    return path;
  };
  if (target.starts_with("/web/")) return under(roots.web, target.substr(5));
  if (target.starts_with("/model/")) return under(roots.model, target.substr(7));
  if (target.starts_with("/vendor/")) {
    const std::string_view rest = target.substr(8);
    for (const std::string_view package : {"three/", "urdf-loader/", "uplot/"}) {
      if (rest.starts_with(package)) return under(roots.vendor, rest);
    }
  }
  return std::nullopt;
}

}  // namespace

class PageSession;

struct detail::ServerState {
  net::io_context io{1};
  tcp::acceptor acceptor{io};
  net::steady_timer acceptPause{io};
  WebRoots roots;
  WebServer::Handler handler;
  std::thread thread;
  std::atomic<int> pageCount{0};
  // The server's thread only:
  std::set<std::shared_ptr<PageSession>> pages;
  Shared latestFrame;
  std::vector<std::pair<std::string, Shared>> messages;  // by kind, in order of first publication

  void accept();
};

class PageSession : public std::enable_shared_from_this<PageSession> {
 public:
  PageSession(tcp::socket socket, detail::ServerState* server) : ws_(std::move(socket)), server_(server) {}

  void start(const http::request<http::string_body>& request) {
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.read_message_max(kMaxClientMessage);
    ws_.async_accept(request, [self = shared_from_this()](beast::error_code error) {
      if (error) return;
      self->server_->pages.insert(self);
      ++self->server_->pageCount;
      for (const auto& [kind, message] : self->server_->messages) self->queueText(message);
      if (self->server_->latestFrame) self->queueFrame(self->server_->latestFrame);
      self->read();
    });
  }

  void queueText(Shared message) {
    if (closed_) return;
    if (texts_.size() >= kMaxQueuedMessages) return close();
    texts_.push_back(std::move(message));
    // A frame waiting here is older than the message, and may be laid out as the message (new
    // signals, a new hello) no longer says: the next frame replaces it.
    pendingFrame_.reset();
    write();
  }
  void queueFrame(Shared frame) {
    if (closed_) return;
    pendingFrame_ = std::move(frame);
    write();
  }

 private:
  void read() {
    ws_.async_read(buffer_, [self = shared_from_this()](beast::error_code error, std::size_t) {
      if (error) return self->close();
      if (!self->ws_.got_text()) {
        self->buffer_.consume(self->buffer_.size());
        self->reply(errorMessage("the viewer reads text messages only"));
        return self->read();
      }
      const std::string text = beast::buffers_to_string(self->buffer_.data());
      self->buffer_.consume(self->buffer_.size());
      try {
        const ClientMessage message = parseClientMessage(text);
        std::weak_ptr<PageSession> weak = self;
        net::io_context& io = self->server_->io;
        self->server_->handler(message, [weak, &io](std::string json) {
          net::post(io, [weak, shared = std::make_shared<const std::string>(std::move(json))] {
            if (const auto page = weak.lock()) page->queueText(shared);
          });
        });
      } catch (const std::exception& error) {
        self->reply(errorMessage(error.what()));
      }
      self->read();
    });
  }

  void reply(std::string json) { queueText(std::make_shared<const std::string>(std::move(json))); }

  void write() {
    if (writing_ || closed_) return;
    Shared next;
    if (!texts_.empty()) {
      next = std::move(texts_.front());
      texts_.pop_front();
      ws_.text(true);
    } else if (pendingFrame_) {
      next = std::move(pendingFrame_);
      pendingFrame_.reset();
      ws_.binary(true);
    } else {
      return;
    }
    writing_ = true;
    ws_.async_write(net::buffer(*next), [self = shared_from_this(), next](beast::error_code error, std::size_t) {
      self->writing_ = false;
      if (error) return self->close();
      self->write();
    });
  }

  void close() {
    if (closed_) return;
    closed_ = true;
    texts_.clear();
    pendingFrame_.reset();
    if (server_->pages.erase(shared_from_this()) > 0) --server_->pageCount;
    beast::error_code ignored;
    beast::get_lowest_layer(ws_).socket().shutdown(tcp::socket::shutdown_both, ignored);
  }

  websocket::stream<beast::tcp_stream> ws_;
  detail::ServerState* server_;
  beast::flat_buffer buffer_;
  std::deque<Shared> texts_;
  Shared pendingFrame_;
  bool writing_ = false;
  bool closed_ = false;
};

namespace {

class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket socket, detail::ServerState* server) : stream_(std::move(socket)), server_(server) {}

  void read() {
    parser_.emplace();
    parser_->header_limit(16 * 1024);
    parser_->body_limit(1024);
    stream_.expires_after(std::chrono::seconds(30));
    http::async_read(stream_, buffer_, *parser_, [self = shared_from_this()](beast::error_code error, std::size_t) {
      if (error) return self->shutdown();
      self->handle(self->parser_->release());
    });
  }

 private:
  void handle(const http::request<http::string_body>& request) {
    if (websocket::is_upgrade(request)) {
      // A page of another site open in the operator's browser may not read the robot.
      if (!sameOrigin(request))
        return sendText(request, http::status::forbidden, "the page's origin is not this viewer\n");
      if (request.target() == "/ws") {
        stream_.expires_never();
        std::make_shared<PageSession>(stream_.release_socket(), server_)->start(request);
        return;
      }
      return sendText(request, http::status::not_found, "WebSocket only on /ws\n");
    }
    if (request.method() != http::verb::get && request.method() != http::verb::head)
      return sendText(request, http::status::method_not_allowed, "GET or HEAD only\n");
    const std::optional<std::filesystem::path> path =
        resolveTarget(std::string_view(request.target().data(), request.target().size()), server_->roots);
    if (!path) return sendText(request, http::status::not_found, "not found\n");
    http::file_body::value_type body;
    beast::error_code error;
    body.open(path->c_str(), beast::file_mode::scan, error);
    if (error || !std::filesystem::is_regular_file(*path))
      return sendText(request, http::status::not_found, "not found\n");
    const std::uint64_t size = body.size();
    auto response =
        std::make_shared<http::response<http::file_body>>(std::piecewise_construct, std::make_tuple(std::move(body)),
                                                          std::make_tuple(http::status::ok, request.version()));
    response->set(http::field::content_type, contentType(*path));
    response->set(http::field::cache_control, "no-cache");
    response->content_length(size);
    response->keep_alive(request.keep_alive());
    if (request.method() == http::verb::head) {
      http::response<http::empty_body> head{http::status::ok, request.version()};
      head.set(http::field::content_type, contentType(*path));
      head.content_length(size);
      head.keep_alive(request.keep_alive());
      return send(std::make_shared<http::response<http::empty_body>>(std::move(head)));
    }
    send(response);
  }

  // A browser says where the page that opens a WebSocket comes from; other clients say nothing.
  static bool sameOrigin(const http::request<http::string_body>& request) {
    const auto origin = request.find(http::field::origin);
    if (origin == request.end()) return true;
    const std::string host(request[http::field::host]);
    return !host.empty() && std::string(origin->value()) == "http://" + host;
  }

  void sendText(const http::request<http::string_body>& request, http::status status, std::string text) {
    if (request.method() == http::verb::head) {
      auto head = std::make_shared<http::response<http::empty_body>>(status, request.version());
      head->set(http::field::content_type, "text/plain; charset=utf-8");
      head->content_length(text.size());
      head->keep_alive(request.keep_alive());
      return send(head);
    }
    auto response = std::make_shared<http::response<http::string_body>>(status, request.version());
    response->set(http::field::content_type, "text/plain; charset=utf-8");
    response->body() = std::move(text);
    response->prepare_payload();
    response->keep_alive(request.keep_alive());
    send(response);
  }

  template <typename Response> void send(std::shared_ptr<Response> response) {
    stream_.expires_after(std::chrono::seconds(120));  // a mesh to a slow page takes its time
    http::async_write(stream_, *response, [self = shared_from_this(), response](beast::error_code error, std::size_t) {
      if (error || !response->keep_alive()) return self->shutdown();
      self->read();
    });
  }

  void shutdown() {
    beast::error_code ignored;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
  }

  beast::tcp_stream stream_;
  detail::ServerState* server_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
};

}  // namespace

void detail::ServerState::accept() {
  acceptor.async_accept([this](beast::error_code error, tcp::socket socket) {
    if (error == net::error::operation_aborted) return;
    if (!error) {
      std::make_shared<HttpSession>(std::move(socket), this)->read();
      return accept();
    }
    // Out of file descriptors, say: accepting again at once would spin.
    acceptPause.expires_after(std::chrono::milliseconds(100));
    acceptPause.async_wait([this](beast::error_code waited) {
      if (waited != net::error::operation_aborted) accept();
    });
  });
}

WebServer::WebServer(const std::string& listen, WebRoots roots, Handler handler)
    : impl_(std::make_unique<detail::ServerState>()) {
  const ListenAddress address = parseListenAddress(listen);
  impl_->roots = std::move(roots);
  impl_->handler = std::move(handler);
  try {
    const tcp::endpoint endpoint(net::ip::make_address(address.address), address.port);
    impl_->acceptor.open(endpoint.protocol());
    impl_->acceptor.set_option(net::socket_base::reuse_address(true));
    impl_->acceptor.bind(endpoint);
    impl_->acceptor.listen();
  } catch (const std::exception& error) {
    throw std::runtime_error("cannot listen on " + listen + ": " + error.what());
  }
  impl_->accept();
  impl_->thread = std::thread([impl = impl_.get()] { impl->io.run(); });
}

// The sessions' pending operations, and the sessions with them, go when the io_context does.
WebServer::~WebServer() {
  net::post(impl_->io, [impl = impl_.get()] {
    beast::error_code ignored;
    impl->acceptor.close(ignored);
    impl->acceptPause.cancel();
    impl->io.stop();
  });
  impl_->thread.join();
}

std::string WebServer::url() const {
  const tcp::endpoint endpoint = impl_->acceptor.local_endpoint();
  const std::string host =
      endpoint.address().is_v6() ? "[" + endpoint.address().to_string() + "]" : endpoint.address().to_string();
  return "http://" + host + ":" + std::to_string(endpoint.port()) + "/";
}

std::uint16_t WebServer::port() const { return impl_->acceptor.local_endpoint().port(); }

void WebServer::publishFrame(std::string bytes) {
  net::post(impl_->io, [impl = impl_.get(), frame = std::make_shared<const std::string>(std::move(bytes))] {
    impl->latestFrame = frame;
    const std::vector<std::shared_ptr<PageSession>> pages(impl->pages.begin(), impl->pages.end());
    for (const auto& page : pages) page->queueFrame(frame);
  });
}

void WebServer::publishMessage(const std::string& kind, std::string json) {
  net::post(impl_->io, [impl = impl_.get(), kind, message = std::make_shared<const std::string>(std::move(json))] {
    auto known = std::find_if(impl->messages.begin(), impl->messages.end(),
                              [&](const auto& entry) { return entry.first == kind; });
    if (known == impl->messages.end())
      impl->messages.emplace_back(kind, message);
    else
      known->second = message;
    // A copy: a page that fails while being sent to leaves the set.
    const std::vector<std::shared_ptr<PageSession>> pages(impl->pages.begin(), impl->pages.end());
    for (const auto& page : pages) page->queueText(message);
  });
}

int WebServer::pages() const { return impl_->pageCount.load(); }

}  // namespace sot::viewer
