#ifndef VLPG_SERVER_HTTP_BASE64_H_
#define VLPG_SERVER_HTTP_BASE64_H_

#include <optional>
#include <string>
#include <string_view>

namespace vlpg::server::http {

// Standard base64 (RFC 4648, '+' '/', '=' padding).
std::string base64_encode(std::string_view bytes);
// nullopt when 'text' is not canonical padded base64.
std::optional<std::string> base64_decode(std::string_view text);

}  // namespace vlpg::server::http

#endif  // VLPG_SERVER_HTTP_BASE64_H_
