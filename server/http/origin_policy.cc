#include "server/http/origin_policy.h"

#include <algorithm>
#include <boost/asio/ip/address.hpp>
#include <cctype>
#include <optional>
#include <utility>

namespace vlpg::server::http {
namespace {

namespace ip = boost::asio::ip;

std::string lower(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

std::vector<std::string> lower_all(std::vector<std::string> values) {
  for (std::string& v : values) v = lower(v);
  return values;
}

bool is_port(std::string_view text) {
  return std::all_of(text.begin(), text.end(),
                     [](unsigned char c) { return std::isdigit(c) != 0; });
}

bool is_reg_name(std::string_view text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](unsigned char c) {
    return std::isalnum(c) != 0 || c == '-' || c == '.' || c == '_';
  });
}

// 'text' as an address, an IPv4-mapped IPv6 address as its IPv4 one; nullopt when not one.
std::optional<ip::address> address_of(std::string_view text) {
  boost::system::error_code ec;
  ip::address a = ip::make_address(std::string(text), ec);
  if (ec) return std::nullopt;
  if (a.is_v6() && a.to_v6().is_v4_mapped()) {
    return ip::address(ip::make_address_v4(ip::v4_mapped, a.to_v6()));
  }
  return a;
}

}  // namespace

std::string host_name(std::string_view host) {
  std::string_view name;
  std::string_view port;
  if (!host.empty() && host.front() == '[') {
    const std::size_t close = host.find(']');
    if (close == std::string_view::npos) return "";
    name = host.substr(1, close - 1);
    const std::string_view rest = host.substr(close + 1);
    if (!rest.empty() && rest.front() != ':') return "";
    port = rest.empty() ? rest : rest.substr(1);
    if (!address_of(name) || !address_of(name)->is_v6()) return "";
  } else {
    const std::size_t colon = host.find(':');
    name = host.substr(0, colon);
    port = colon == std::string_view::npos ? std::string_view() : host.substr(colon + 1);
    if (!is_reg_name(name)) return "";
  }
  if (!is_port(port)) return "";
  if (name.size() > 1 && name.back() == '.') name.remove_suffix(1);
  return lower(name);
}

bool valid_origin(std::string_view origin) {
  for (const std::string_view scheme :
       {std::string_view("http://"), std::string_view("https://")}) {
    if (origin.starts_with(scheme)) return !host_name(origin.substr(scheme.size())).empty();
  }
  return false;
}

OriginPolicy::OriginPolicy(std::string bind, std::vector<std::string> allowed_hosts,
                           std::vector<std::string> allowed_origins)
    : bind_(std::move(bind)),
      allowed_hosts_(lower_all(std::move(allowed_hosts))),
      allowed_origins_(lower_all(std::move(allowed_origins))) {}

bool OriginPolicy::host_allowed(std::string_view host, std::string_view local_address) const {
  if (host.empty()) return true;
  const std::string name = host_name(host);
  if (name.empty()) return false;
  if (name == "localhost" || name.ends_with(".localhost")) return true;
  if (std::find(allowed_hosts_.begin(), allowed_hosts_.end(), name) != allowed_hosts_.end()) {
    return true;
  }
  // An address in Host cannot come from DNS rebinding; still, only our own are accepted.
  const std::optional<ip::address> address = address_of(name);
  if (!address) return false;
  if (address->is_loopback()) return true;
  const std::optional<ip::address> bound = address_of(bind_);
  if (bound && !bound->is_unspecified() && *bound == *address) return true;
  const std::optional<ip::address> local = address_of(local_address);
  return local && *local == *address;
}

bool OriginPolicy::origin_allowed(std::string_view origin, std::string_view host) const {
  if (origin.empty()) return true;
  const std::string o = lower(origin);
  if (std::find(allowed_origins_.begin(), allowed_origins_.end(), o) != allowed_origins_.end()) {
    return true;
  }
  if (host.empty()) return false;
  const std::string h = lower(host);
  return o == "http://" + h || o == "https://" + h;
}

}  // namespace vlpg::server::http
