#ifndef VLPG_SERVER_HTTP_WEBSOCKET_UPGRADE_H_
#define VLPG_SERVER_HTTP_WEBSOCKET_UPGRADE_H_

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/http.hpp>

namespace vlpg::server::http {

// A connection whose request asked for a WebSocket upgrade at a path registered with
// HttpServer::add_websocket_endpoint(): the socket (its executor is the connection's strand)
// and the request, ready for websocket::stream::async_accept(request).
struct UpgradedConnection {
  boost::asio::ip::tcp::socket socket;
  boost::beast::http::request<boost::beast::http::string_body> request;
};

}  // namespace vlpg::server::http

#endif  // VLPG_SERVER_HTTP_WEBSOCKET_UPGRADE_H_
