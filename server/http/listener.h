#ifndef VLPG_SERVER_HTTP_LISTENER_H_
#define VLPG_SERVER_HTTP_LISTENER_H_

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core/error.hpp>
#include <memory>

#include "server/http/http_session.h"

namespace vlpg::server::http {

// Accepts connections and starts an HttpSession for each on its own strand (Beast chat-multi's
// listener).
class Listener : public std::enable_shared_from_this<Listener> {
 public:
  // Opens, binds and listens on 'endpoint'; throws std::runtime_error naming it on failure.
  Listener(boost::asio::io_context& ioc, const boost::asio::ip::tcp::endpoint& endpoint,
           std::shared_ptr<const SessionContext> context);
  // Takes over 'native_listener', a socket already listening (see duplicate_native()) for
  // 'protocol'; throws std::runtime_error when it cannot be adopted (then it is closed).
  Listener(boost::asio::io_context& ioc, const boost::asio::ip::tcp& protocol, int native_listener,
           std::shared_ptr<const SessionContext> context);

  // A duplicate of the listening socket (close-on-exec), owned by the caller: the kernel keeps
  // queueing connections on it after this listener closes. Throws std::runtime_error.
  int duplicate_native() const;

  unsigned short port() const;
  void run();
  // Stops accepting; must run on the I/O context.
  void stop();

 private:
  void do_accept();
  void on_accept(boost::beast::error_code ec, boost::asio::ip::tcp::socket socket);

  boost::asio::io_context& ioc_;
  boost::asio::ip::tcp::acceptor acceptor_;
  std::shared_ptr<const SessionContext> context_;
};

}  // namespace vlpg::server::http

#endif  // VLPG_SERVER_HTTP_LISTENER_H_
