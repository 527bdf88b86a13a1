#ifndef VLPG_SERVER_HTTP_STATIC_FILES_H_
#define VLPG_SERVER_HTTP_STATIC_FILES_H_

#include <cstdint>
#include <filesystem>
#include <string>

#include "server/http/http_types.h"

namespace vlpg::server::http {

// Serves the files under one folder (the dashboard's web root). A path resolves inside the
// folder or not at all: '..' segments (also percent-encoded), NUL bytes and backslashes are
// refused, and symbolic links are followed only when their target stays inside the root.
class StaticFiles {
 public:
  // Files larger than this are refused (the dashboard is small).
  static constexpr std::uintmax_t kMaxFileBytes = 16u << 20;

  // 'root' need not exist (then every path is 404); it is resolved once, here.
  explicit StaticFiles(const std::filesystem::path& root);

  // The file for the request path 'path' (still percent-encoded); "/" and paths ending in
  // '/' mean their index.html. 404 for missing or escaping paths, 400 for malformed ones.
  HttpResponse serve(const std::string& path) const;

  // The Content-Type for 'file' by its extension (application/octet-stream if unknown).
  static std::string content_type(const std::filesystem::path& file);

 private:
  std::filesystem::path root_;  // Canonical, or empty when the folder does not exist.
};

}  // namespace vlpg::server::http

#endif  // VLPG_SERVER_HTTP_STATIC_FILES_H_
