#include "server/cli/startup_server.h"

#include <chrono>
#include <nlohmann/json.hpp>
#include <string_view>
#include <utility>

namespace vlpg::server {
namespace {

// The dashboard's address before it is served: a page that says why and reloads.
constexpr char kStartingPage[] =
    "<!doctype html><meta charset=utf-8><meta http-equiv=refresh content=3>"
    "<title>vlpg-nav is starting</title><p>vlpg-nav is building its graph (the first start "
    "explores the house, about a minute at most); this page reloads until it is ready.";

}  // namespace

StartupServer::StartupServer(http::HttpServerOptions options)
    : hub_(std::make_shared<http::StreamHub>(http::StreamHubOptions{})) {
  options.shutdown_grace = std::chrono::milliseconds(0);  // Nothing to wait for.
  router_.add("GET", "/healthz", http::RouteAccess::kRead,
              [this](const http::RouteRequest&) { return health(); });
  router_.set_fallback([](const http::RouteRequest&) {
    http::HttpResponse page;
    page.status = 503;
    page.content_type = "text/html; charset=utf-8";
    page.body = kStartingPage;
    page.headers.emplace_back("Retry-After", "3");
    return page;
  });
  server_ = std::make_unique<http::HttpServer>(std::move(options), router_, metrics_, hub_, log_);
  port_ = server_->listen();
  thread_ = std::thread([this] {
    server_->run([this](std::string_view reason) {
      if (reason != "stop()") signalled_ = true;
    });
  });
}

StartupServer::~StartupServer() { stop(); }

void StartupServer::set_status(std::string status) {
  const std::lock_guard lock(mutex_);
  status_ = std::move(status);
}

http::HttpResponse StartupServer::health() const {
  const std::lock_guard lock(mutex_);
  return http::json_response(503, {{"status", status_}});
}

bool StartupServer::stop() {
  if (thread_.joinable()) {
    server_->stop();
    thread_.join();
    server_.reset();  // Frees the port and the signal handlers for the service's server.
  }
  return signalled_;
}

}  // namespace vlpg::server
