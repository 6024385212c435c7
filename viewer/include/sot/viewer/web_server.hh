// The viewer's HTTP and WebSocket server (Boost.Beast, one thread of its own). It serves the page,
// its JavaScript, and the robot's model from three folders, and on /ws streams to every page the
// latest robot frame and the latest message of each kind (hello, status, stack, ...). A page that
// connects late gets them all at once; a slow page gets the newest frame, never a backlog.
#pragma once

#include <sot/viewer/json.hh>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

namespace sot::viewer {

namespace detail {
struct ServerState;
}

struct WebRoots {
  std::filesystem::path web;     // served at / (index.html) and /web/
  std::filesystem::path vendor;  // node_modules: /vendor/three/, /vendor/urdf-loader/, /vendor/uplot/
  std::filesystem::path model;   // the URDF folder: /model/hrp2.urdf, /model/meshes/
};

class WebServer {
 public:
  // Sends one JSON text to the page a message came from (if it is still there). Thread-safe.
  using Reply = std::function<void(std::string json)>;
  // Called on the server's thread for each message a page sends; must not block.
  using Handler = std::function<void(const ClientMessage&, const Reply&)>;

  // Binds "ADDRESS:PORT" now (port 0: any free one); throws std::runtime_error naming the address.
  WebServer(const std::string& listen, WebRoots roots, Handler handler);
  ~WebServer();
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;

  // "http://127.0.0.1:8080/"
  std::string url() const;
  std::uint16_t port() const;

  // Thread-safe. The frame goes to every page; a message replaces the last one of its kind and goes
  // to every page, and to each one that connects later.
  void publishFrame(std::string bytes);
  void publishMessage(const std::string& kind, std::string json);
  // Pages connected now.
  int pages() const;

 private:
  std::unique_ptr<detail::ServerState> impl_;
};

// "127.0.0.1:8080" → address and port; throws std::invalid_argument.
struct ListenAddress {
  std::string address;
  std::uint16_t port = 0;
};
ListenAddress parseListenAddress(const std::string& text);

}  // namespace sot::viewer
