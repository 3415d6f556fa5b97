// The studio's web server (cpp-httplib): the page, its scripts and the JSON API of
// docs/studio.md, on the loopback address only. Every request must carry the random token of
// the printed address (?token=... or the X-Hardpoint-Token header), or it gets 403: another
// user of the machine, or a web page elsewhere, cannot drive the session.
#pragma once

#include <memory>
#include <mutex>
#include <string>

#include "studio/session.hpp"

namespace httplib {
class Server;
}

namespace hardpoint::studio {

struct ServerOptions {
  std::string host = "127.0.0.1";  // loopback only: the studio is not a network service
  int port = 0;                    // 0: any free port
  std::size_t max_request_bytes = 64 * 1024;  // larger requests get 413
  void validate() const;           // std::invalid_argument naming the field
};

// A 128-bit random token as 32 hexadecimal digits (std::random_device: the system's source).
std::string random_token();

class Server {
 public:
  // Binds the port; IoError if it cannot (taken, not allowed).
  Server(Session& session, ServerOptions options, std::string token = random_token());
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  int port() const { return port_; }
  const std::string& token() const { return token_; }
  std::string address() const;  // http://127.0.0.1:PORT/?token=TOKEN
  // Serves until stop(); checks the model file for changes every `poll` meanwhile.
  void run(std::chrono::milliseconds poll = std::chrono::milliseconds(300));
  void stop();  // from any thread (the command's signal thread)

 private:
  Session& session_;
  std::mutex lock_;   // one request (or file check) at a time changes or reads the session
  ServerOptions options_;
  std::string token_;
  std::unique_ptr<httplib::Server> http_;
  int port_ = 0;
};

}  // namespace hardpoint::studio
