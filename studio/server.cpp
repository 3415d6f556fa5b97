#include "studio/server.hpp"

#include <fmt/format.h>
#include <httplib.h>

#include <chrono>
#include <condition_variable>
#include <random>
#include <thread>

#include "base/errors.hpp"
#include "report/assets.hpp"
#include "studio/assets.hpp"

namespace hardpoint::studio {
namespace {

using json = nlohmann::json;

void send_json(httplib::Response& res, int status, const json& body) {
  res.status = status;
  res.set_content(body.dump(), "application/json");
}

// The same time for every wrong token of a given length: no early exit to measure.
bool same(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

}  // namespace

void ServerOptions::validate() const {
  if (host != "127.0.0.1" && host != "::1" && host != "localhost")
    throw std::invalid_argument(fmt::format("host: {} is not a loopback address", host));
  if (port < 0 || port > 65535) throw std::invalid_argument(fmt::format("port: {} is not 0..65535", port));
  if (max_request_bytes == 0) throw std::invalid_argument("max_request_bytes: must be positive");
}

std::string random_token() {
  std::random_device source;
  std::string token;
  for (int i = 0; i < 4; ++i) token += fmt::format("{:08x}", std::uint32_t(source()));
  return token;
}

Server::Server(Session& session, ServerOptions options, std::string token)
    : session_(session), options_(std::move(options)), token_(std::move(token)), http_(std::make_unique<httplib::Server>()) {
  options_.validate();
  httplib::Server& http = *http_;
  http.set_payload_max_length(options_.max_request_bytes);
  // Headers and body go out in separate writes: without this, Nagle and the delayed ACK hold
  // every answer back by about 40 ms.
  http.set_tcp_nodelay(true);
  http.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    const std::string given = req.has_param("token") ? req.get_param_value("token") : req.get_header_value("X-Hardpoint-Token");
    if (same(given, token_)) return httplib::Server::HandlerResponse::Unhandled;
    res.status = 403;
    res.set_content("403 forbidden: the studio answers only requests that carry the token of the address it printed\n",
                    "text/plain");
    return httplib::Server::HandlerResponse::Handled;
  });
  // The page: its scripts' addresses carry the token too.
  http.Get("/", [this](const httplib::Request&, httplib::Response& res) {
    std::string page(asset("studio.html"));
    for (std::size_t at; (at = page.find("%TOKEN%")) != std::string::npos;) page.replace(at, 7, token_);
    res.set_content(page, "text/html; charset=utf-8");
  });
  for (const char* name : {"three.min.js", "view3d.js", "studio.js", "studio.css"}) {
    http.Get(fmt::format("/{}", name), [name](const httplib::Request&, httplib::Response& res) {
      const std::string_view text = report::asset(name).empty() ? asset(name) : report::asset(name);
      res.set_content(std::string(text), std::string_view(name).ends_with(".css") ? "text/css" : "text/javascript");
    });
  }
  // The API's answers: the design (binary, studio/session.hpp encode) with its server time.
  const auto design = [](httplib::Response& res, const Evaluation& e, std::chrono::steady_clock::time_point start) {
    std::string body = encode(e);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    res.set_header("Server-Timing", fmt::format("studio;dur={:.3f}", ms));
    res.set_content(std::move(body), "application/octet-stream");
  };
  http.Get("/api/state", [this, design](const httplib::Request&, httplib::Response& res) {
    const auto start = std::chrono::steady_clock::now();
    const std::lock_guard hold(lock_);
    design(res, session_.state(), start);
  });
  http.Get("/api/status", [this](const httplib::Request&, httplib::Response& res) {
    const std::lock_guard hold(lock_);
    send_json(res, 200, session_.status());
  });
  http.Post("/api/evaluate", [this, design](const httplib::Request& req, httplib::Response& res) {
    const auto start = std::chrono::steady_clock::now();
    const json request = json::parse(req.body, nullptr, false);
    if (request.is_discarded()) return send_json(res, 400, {{"error", "the request is not valid JSON"}});
    const std::lock_guard hold(lock_);
    try {
      design(res, session_.evaluate(request), start);
    } catch (const RequestError& e) {
      send_json(res, e.status, {{"error", e.what()}, {"revision", session_.revision()}});
    }
  });
  http.Post("/api/save", [this](const httplib::Request& req, httplib::Response& res) {
    const json request = json::parse(req.body, nullptr, false);
    if (request.is_discarded()) return send_json(res, 400, {{"error", "the request is not valid JSON"}});
    const std::lock_guard hold(lock_);
    try {
      send_json(res, 200, session_.save(request));
    } catch (const RequestError& e) {
      send_json(res, e.status, {{"error", e.what()}});
    }
  });
  // Anything a handler did not foresee: the message, and the session as it was.
  http.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
    std::string what = "unknown error";
    try {
      std::rethrow_exception(ep);
    } catch (const std::exception& e) {
      what = e.what();
    } catch (...) {
    }
    send_json(res, 500, {{"error", what}});
  });
  port_ = options_.port == 0 ? http.bind_to_any_port(options_.host) : (http.bind_to_port(options_.host, options_.port) ? options_.port : -1);
  if (port_ < 0)
    throw IoError(fmt::format("cannot listen on {} port {}: {}", options_.host, options_.port,
                              options_.port ? "taken, or not allowed" : "no free port"));
}

Server::~Server() = default;

std::string Server::address() const {
  return fmt::format("http://{}:{}/?token={}", options_.host == "::1" ? "[::1]" : options_.host, port_, token_);
}

void Server::run(std::chrono::milliseconds poll) {
  std::mutex m;
  std::condition_variable stopped;
  bool done = false;
  std::thread watcher([&] {
    std::unique_lock wait(m);
    while (!stopped.wait_for(wait, poll, [&] { return done; })) {
      const std::lock_guard hold(lock_);
      session_.poll_file();
    }
  });
  http_->listen_after_bind();
  {
    const std::lock_guard hold(m);
    done = true;
  }
  stopped.notify_all();
  watcher.join();
}

void Server::stop() { http_->stop(); }

}  // namespace hardpoint::studio
