#include "server/http/listener.h"

#include <fcntl.h>
#include <unistd.h>

#include <boost/asio/dispatch.hpp>
#include <boost/asio/strand.hpp>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace vlpg::server::http {

namespace net = boost::asio;
using tcp = net::ip::tcp;

namespace {

void check(boost::beast::error_code ec, const char* what, const tcp::endpoint& endpoint) {
  if (!ec) return;
  throw std::runtime_error(std::string("cannot ") + what + " " + endpoint.address().to_string() +
                           ":" + std::to_string(endpoint.port()) + ": " + ec.message());
}

}  // namespace

Listener::Listener(net::io_context& ioc, const tcp::endpoint& endpoint,
                   std::shared_ptr<const SessionContext> context)
    : ioc_(ioc), acceptor_(net::make_strand(ioc)), context_(std::move(context)) {
  boost::beast::error_code ec;
  acceptor_.open(endpoint.protocol(), ec);
  check(ec, "open a socket for", endpoint);
  acceptor_.set_option(net::socket_base::reuse_address(true), ec);
  check(ec, "set SO_REUSEADDR on", endpoint);
  acceptor_.bind(endpoint, ec);
  check(ec, "bind", endpoint);
  acceptor_.listen(net::socket_base::max_listen_connections, ec);
  check(ec, "listen on", endpoint);
}

Listener::Listener(net::io_context& ioc, const tcp& protocol, int native_listener,
                   std::shared_ptr<const SessionContext> context)
    : ioc_(ioc), acceptor_(net::make_strand(ioc)), context_(std::move(context)) {
  boost::beast::error_code ec;
  acceptor_.assign(protocol, native_listener, ec);
  if (ec) {
    ::close(native_listener);
    throw std::runtime_error("cannot take over listening socket " +
                             std::to_string(native_listener) + ": " + ec.message());
  }
}

int Listener::duplicate_native() const {
  // const_cast: native_handle() is non-const in Asio although it only reads the descriptor.
  const int fd = const_cast<tcp::acceptor&>(acceptor_).native_handle();
  const int copy = ::fcntl(fd, F_DUPFD_CLOEXEC, 0);
  if (copy < 0) {
    throw std::runtime_error(std::string("cannot duplicate the listening socket: ") +
                             std::strerror(errno));
  }
  return copy;
}

unsigned short Listener::port() const { return acceptor_.local_endpoint().port(); }

void Listener::run() { do_accept(); }

void Listener::stop() {
  net::dispatch(acceptor_.get_executor(), [self = shared_from_this()] {
    boost::beast::error_code ignored;
    self->acceptor_.close(ignored);
  });
}

void Listener::do_accept() {
  acceptor_.async_accept(net::make_strand(ioc_), boost::beast::bind_front_handler(
                                                     &Listener::on_accept, shared_from_this()));
}

void Listener::on_accept(boost::beast::error_code ec, tcp::socket socket) {
  if (ec == net::error::operation_aborted || !acceptor_.is_open()) return;  // Stopped.
  if (!ec) {
    boost::beast::error_code ignored;
    socket.set_option(tcp::no_delay(true), ignored);
    std::make_shared<HttpSession>(std::move(socket), context_)->run();
  }
  // An accept error (e.g. EMFILE) drops that one connection; keep accepting.
  do_accept();
}

}  // namespace vlpg::server::http
