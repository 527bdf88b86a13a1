#include "server/http/static_files.h"

#include <fstream>
#include <iterator>
#include <string_view>
#include <system_error>
#include <utility>

#include "server/http/api_error.h"

namespace vlpg::server::http {
namespace {

HttpResponse not_found(const std::string& path) {
  return error_response(404, "not_found", "no file " + path);
}

// True when 'inner' is 'root' or lies below it (both canonical).
bool is_within(const std::filesystem::path& root, const std::filesystem::path& inner) {
  auto r = root.begin();
  auto i = inner.begin();
  for (; r != root.end(); ++r, ++i) {
    if (i == inner.end() || *r != *i) return false;
  }
  return true;
}

}  // namespace

StaticFiles::StaticFiles(const std::filesystem::path& root) {
  std::error_code ec;
  std::filesystem::path canonical = std::filesystem::canonical(root, ec);
  if (!ec && std::filesystem::is_directory(canonical, ec)) root_ = std::move(canonical);
}

std::string StaticFiles::content_type(const std::filesystem::path& file) {
  constexpr std::pair<std::string_view, std::string_view> kTypes[] = {
      {".html", "text/html; charset=utf-8"},
      {".htm", "text/html; charset=utf-8"},
      {".css", "text/css; charset=utf-8"},
      {".js", "text/javascript; charset=utf-8"},
      {".mjs", "text/javascript; charset=utf-8"},
      {".json", "application/json"},
      {".svg", "image/svg+xml"},
      {".png", "image/png"},
      {".jpg", "image/jpeg"},
      {".jpeg", "image/jpeg"},
      {".ico", "image/x-icon"},
      {".txt", "text/plain; charset=utf-8"},
      {".map", "application/json"},
      {".wasm", "application/wasm"},
      {".woff2", "font/woff2"},
  };
  const std::string extension = file.extension().string();
  for (const auto& [ext, type] : kTypes) {
    if (ext == extension) return std::string(type);
  }
  return "application/octet-stream";
}

HttpResponse StaticFiles::serve(const std::string& path) const {
  std::string decoded;
  if (!percent_decode(path, decoded) || decoded.empty() || decoded.front() != '/') {
    return error_response(400, "invalid_path", "malformed path");
  }
  if (decoded.find('\0') != std::string::npos || decoded.find('\\') != std::string::npos) {
    return error_response(400, "invalid_path", "path holds a NUL byte or a backslash");
  }
  if (root_.empty()) return not_found(path);
  std::filesystem::path relative;
  std::size_t start = 1;
  while (start <= decoded.size()) {
    std::size_t end = decoded.find('/', start);
    if (end == std::string::npos) end = decoded.size();
    const std::string segment = decoded.substr(start, end - start);
    if (segment == "..") return not_found(path);  // Never climb, even if it would stay inside.
    if (!segment.empty() && segment != ".") relative /= segment;
    start = end + 1;
  }
  if (decoded.back() == '/') relative /= "index.html";
  std::error_code ec;
  const std::filesystem::path file = std::filesystem::canonical(root_ / relative, ec);
  if (ec || !is_within(root_, file) || !std::filesystem::is_regular_file(file, ec)) {
    return not_found(path);
  }
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec || size > kMaxFileBytes) return not_found(path);
  std::ifstream in(file, std::ios::binary);
  if (!in) return not_found(path);
  HttpResponse r;
  r.content_type = content_type(file);
  r.body.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  r.headers.emplace_back("Cache-Control", "no-cache");
  return r;
}

}  // namespace vlpg::server::http
