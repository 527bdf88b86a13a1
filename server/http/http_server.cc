#include "server/http/http_server.h"

#include <atomic>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/address.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/steady_timer.hpp>
#include <csignal>
#include <stdexcept>
#include <thread>
#include <vector>

#include "server/http/listener.h"
#include "server/http/origin_policy.h"

namespace vlpg::server::http {

namespace net = boost::asio;

void HttpServerOptions::validate() const {
  boost::system::error_code ec;
  net::ip::make_address(bind, ec);
  if (ec) throw std::invalid_argument("bind must be an IP address, got '" + bind + "'");
  if (io_threads < 1 || io_threads > 256) {
    throw std::invalid_argument("io_threads must be in [1, 256], got " +
                                std::to_string(io_threads));
  }
  if (body_limit_bytes < 1) throw std::invalid_argument("body_limit_bytes must be >= 1");
  if (header_limit_bytes < 1024) throw std::invalid_argument("header_limit_bytes must be >= 1024");
  if (read_timeout.count() <= 0) throw std::invalid_argument("read_timeout must be > 0");
  if (ws_read_message_max_bytes < 64) {
    throw std::invalid_argument("ws_read_message_max_bytes must be >= 64");
  }
  if (ws_idle_timeout.count() <= 0) throw std::invalid_argument("ws_idle_timeout must be > 0");
  if (shutdown_grace.count() < 0) throw std::invalid_argument("shutdown_grace must be >= 0");
  for (const std::string& host : allowed_hosts) {
    if (host_name(host).empty() || host.find(':') != std::string::npos) {
      throw std::invalid_argument("allowed_hosts: '" + host + "' is not a host name");
    }
  }
  for (const std::string& origin : allowed_origins) {
    if (!valid_origin(origin)) {
      throw std::invalid_argument("allowed_origins: '" + origin + "' is not http(s)://host[:port]");
    }
  }
}

struct HttpServer::Impl {
  Impl(HttpServerOptions o, const Router& router, MetricsRegistry& metrics,
       std::shared_ptr<StreamHub> hub_in, JsonLog& log_in)
      : options(std::move(o)),
        ioc(options.io_threads),
        signals(ioc, SIGINT, SIGTERM),
        grace(ioc),
        hub(hub_in),
        log(log_in),
        context(std::make_shared<SessionContext>(SessionContext{
            options,
            router,
            metrics,
            std::move(hub_in),
            log_in,
            {},
            OriginPolicy(options.bind, options.allowed_hosts, options.allowed_origins)})) {}

  void shutdown(const std::string& reason) {
    if (stopping.exchange(true)) return;  // A signal and stop() may race on two threads.
    signals.cancel();
    if (listener) listener->stop();
    log.info("shutting down", {{"reason", reason}});
    if (on_stop) {
      try {
        on_stop(reason);
      } catch (const std::exception& e) {
        log.error("shutdown hook failed", {{"error", e.what()}});
      }
    }
    hub->close_all();
    grace.expires_after(options.shutdown_grace);
    grace.async_wait([this](boost::system::error_code) { ioc.stop(); });
  }

  void run_thread() {
    for (;;) {
      try {
        ioc.run();
        return;
      } catch (const std::exception& e) {  // A handler broke its no-throw contract.
        log.error("I/O handler threw", {{"error", e.what()}});
      }
    }
  }

  HttpServerOptions options;
  net::io_context ioc;
  net::signal_set signals;
  net::steady_timer grace;
  std::shared_ptr<StreamHub> hub;
  JsonLog& log;
  std::shared_ptr<SessionContext> context;  // Mutable until listen().
  std::shared_ptr<Listener> listener;
  std::function<void(std::string_view)> on_stop;
  std::atomic<bool> stopping{false};
};

HttpServer::HttpServer(HttpServerOptions options, const Router& router, MetricsRegistry& metrics,
                       std::shared_ptr<StreamHub> hub, JsonLog& log) {
  options.validate();
  impl_ = std::make_unique<Impl>(std::move(options), router, metrics, std::move(hub), log);
}

HttpServer::~HttpServer() = default;

void HttpServer::add_websocket_endpoint(std::string path, RouteAccess access,
                                        UpgradeHandler handler) {
  if (path == impl_->options.stream_path || impl_->context->upgrades.count(path) != 0) {
    throw std::invalid_argument("add_websocket_endpoint: " + path + " is already registered");
  }
  impl_->context->upgrades.emplace(std::move(path), UpgradeEndpoint{access, std::move(handler)});
}

unsigned short HttpServer::listen() {
  const net::ip::tcp::endpoint endpoint(net::ip::make_address(impl_->options.bind),
                                        impl_->options.port);
  impl_->listener = std::make_shared<Listener>(impl_->ioc, endpoint, impl_->context);
  impl_->listener->run();
  return impl_->listener->port();
}

unsigned short HttpServer::adopt(int native_listener) {
  const net::ip::address address = net::ip::make_address(impl_->options.bind);
  impl_->listener = std::make_shared<Listener>(
      impl_->ioc, address.is_v6() ? net::ip::tcp::v6() : net::ip::tcp::v4(), native_listener,
      impl_->context);
  impl_->listener->run();
  return impl_->listener->port();
}

int HttpServer::duplicate_listener() const {
  if (!impl_->listener) throw std::logic_error("duplicate_listener: call listen() first");
  return impl_->listener->duplicate_native();
}

void HttpServer::run(const std::function<void(std::string_view reason)>& on_stop) {
  impl_->on_stop = on_stop;
  impl_->signals.async_wait([this](boost::system::error_code ec, int signal) {
    if (ec) return;
    impl_->shutdown(signal == SIGINT ? "SIGINT" : "SIGTERM");
  });
  std::vector<std::thread> threads;
  threads.reserve(static_cast<std::size_t>(impl_->options.io_threads - 1));
  for (int i = 1; i < impl_->options.io_threads; ++i) {
    threads.emplace_back([this] { impl_->run_thread(); });
  }
  impl_->run_thread();
  for (std::thread& t : threads) t.join();
}

void HttpServer::stop() {
  net::post(impl_->ioc, [this] { impl_->shutdown("stop()"); });
}

}  // namespace vlpg::server::http
