#include "server/http/ws_connection.h"

#include <array>
#include <stdexcept>
#include <utility>

#include "server/cli/version.h"

namespace vlpg::server::http {

namespace beast = boost::beast;
namespace websocket = beast::websocket;
namespace net = boost::asio;

void WsConnectionOptions::validate() const {
  if (read_message_max_bytes < 64) {
    throw std::invalid_argument("WsConnectionOptions.read_message_max_bytes must be >= 64");
  }
  if (idle_timeout.count() <= 0) {
    throw std::invalid_argument("WsConnectionOptions.idle_timeout must be > 0");
  }
  if (close_grace.count() <= 0) {
    throw std::invalid_argument("WsConnectionOptions.close_grace must be > 0");
  }
  if (send_queue_limit < 1) {
    throw std::invalid_argument("WsConnectionOptions.send_queue_limit must be >= 1");
  }
}

WsConnection::WsConnection(net::ip::tcp::socket&& socket, WsConnectionOptions options,
                           std::size_t latest_slots, WsHandler& handler)
    : ws_(std::move(socket)),
      options_(options),
      handler_(handler),
      outbox_(options.send_queue_limit, latest_slots),
      grace_timer_(ws_.get_executor()) {
  beast::error_code ec;
  const auto endpoint = beast::get_lowest_layer(ws_).socket().remote_endpoint(ec);
  if (!ec) peer_ = endpoint.address().to_string() + ":" + std::to_string(endpoint.port());
}

void WsConnection::configure(beast::role_type role) {
  websocket::stream_base::timeout timeout = websocket::stream_base::timeout::suggested(role);
  timeout.idle_timeout = options_.idle_timeout;
  timeout.keep_alive_pings = options_.keep_alive_pings;
  ws_.set_option(timeout);
  ws_.read_message_max(options_.read_message_max_bytes);
}

void WsConnection::accept(std::shared_ptr<void> owner, Request request, std::string subprotocol) {
  owner_ = owner;
  configure(beast::role_type::server);
  ws_.set_option(websocket::stream_base::decorator(
      [subprotocol = std::move(subprotocol)](websocket::response_type& res) {
        res.set(beast::http::field::server, std::string("vlpg-nav/") + version());
        if (!subprotocol.empty()) res.set(beast::http::field::sec_websocket_protocol, subprotocol);
      }));
  ws_.async_accept(request,
                   [this, owner = std::move(owner)](beast::error_code ec) { on_handshake(ec); });
}

void WsConnection::reject(std::shared_ptr<void> owner, Response response) {
  owner_ = owner;
  rejection_ = std::move(response);
  rejection_.keep_alive(false);
  rejection_.prepare_payload();
  ws_.next_layer().expires_after(std::chrono::seconds(10));
  beast::http::async_write(ws_.next_layer(), rejection_,
                           [this, owner = std::move(owner)](beast::error_code, std::size_t) {
                             beast::error_code ignored;
                             ws_.next_layer().socket().shutdown(net::ip::tcp::socket::shutdown_both,
                                                                ignored);
                           });
}

void WsConnection::handshake(std::shared_ptr<void> owner, std::string host, std::string target,
                             Decorator decorate) {
  owner_ = owner;
  configure(beast::role_type::client);
  ws_.set_option(websocket::stream_base::decorator(
      [decorate = std::move(decorate)](websocket::request_type& req) {
        req.set(beast::http::field::user_agent, std::string("vlpg-nav/") + version());
        if (decorate) decorate(req);
      }));
  ws_.async_handshake(response_, host, target,
                      [this, owner = std::move(owner)](beast::error_code ec) { on_handshake(ec); });
}

void WsConnection::on_handshake(beast::error_code ec) {
  if (ec) return end();  // Refused or failed.
  open_ = true;
  handler_.on_open();
  do_read();
}

void WsConnection::do_read() {
  ws_.async_read(buffer_, [this, owner = owner_.lock()](beast::error_code ec, std::size_t bytes) {
    on_read(ec, bytes);
  });
}

void WsConnection::on_read(beast::error_code ec, std::size_t) {
  if (ec) {
    // Closed (by the peer, or our close finished), timed out, stopped after close_grace, or a
    // message over read_message_max (Beast then fails the connection with 1009).
    return end();
  }
  std::string data = beast::buffers_to_string(buffer_.data());
  buffer_.consume(buffer_.size());
  if (open_) {
    if (ws_.got_text()) {
      handler_.on_text(std::move(data));
    } else {
      handler_.on_binary(std::move(data));
    }
  }
  do_read();  // Also while closing: the peer's close frame ends the read loop.
}

bool WsConnection::send(WsFrame frame) {
  if (!open_) return true;
  if (!outbox_.push(std::move(frame))) return false;
  if (!writing_) do_write();
  return true;
}

bool WsConnection::send_latest(std::size_t slot, WsFrame frame) {
  if (!open_) return false;
  const bool replaced = outbox_.put_latest(slot, std::move(frame));
  if (!writing_) do_write();
  return replaced;
}

void WsConnection::close(std::uint16_t code, std::string reason, std::optional<WsFrame> last) {
  if (!open_) return;
  open_ = false;
  closing_ = true;
  outbox_.clear();  // Never sent now: free it, so a stalled peer holds no more.
  last_ = std::move(last);
  close_code_ = code;
  close_reason_ = std::move(reason);
  start_grace_timer();
  if (!writing_) do_write();
}

void WsConnection::do_write() {
  std::optional<WsFrame> next;
  if (closing_) {
    next = std::move(last_);
    last_.reset();
    if (!next) return do_close();
  } else {
    next = outbox_.pop();
    if (!next) return;
  }
  in_flight_ = std::move(next);
  writing_ = true;
  ws_.binary(in_flight_->binary);
  const std::array<net::const_buffer, 2> buffers{
      net::buffer(in_flight_->head),
      in_flight_->body ? net::buffer(*in_flight_->body) : net::const_buffer()};
  ws_.async_write(buffers, [this, owner = owner_.lock()](beast::error_code ec, std::size_t n) {
    on_write(ec, n);
  });
}

void WsConnection::on_write(beast::error_code ec, std::size_t) {
  writing_ = false;
  in_flight_.reset();
  if (ec) {
    // The peer is gone: stop reading too, so the connection ends now.
    open_ = false;
    closing_ = false;
    outbox_.clear();
    beast::get_lowest_layer(ws_).close();
    return;
  }
  if (open_ || closing_) do_write();
}

void WsConnection::do_close() {
  closing_ = false;
  ws_.async_close(
      websocket::close_reason(static_cast<websocket::close_code>(close_code_), close_reason_),
      [this, owner = owner_.lock()](beast::error_code) {
        // Done or failed: the read loop ends with the close either way.
      });
}

void WsConnection::start_grace_timer() {
  grace_timer_.expires_after(options_.close_grace);
  grace_timer_.async_wait([this, owner = owner_.lock()](beast::error_code ec) {
    if (!ec && !ended_) stop_socket();
  });
}

void WsConnection::stop_socket() {
  // A reset, not a FIN behind the unread data: the peer had its grace period.
  beast::error_code ignored;
  auto& socket = beast::get_lowest_layer(ws_).socket();
  socket.set_option(net::socket_base::linger(true, 0), ignored);
  beast::get_lowest_layer(ws_).close();
}

void WsConnection::end() {
  if (ended_) return;
  ended_ = true;
  open_ = false;
  closing_ = false;
  outbox_.clear();
  last_.reset();
  grace_timer_.cancel();
  handler_.on_closed();
}

}  // namespace vlpg::server::http
