#include "server/api/error_mapping.h"

#include <cctype>
#include <string>

namespace vlpg::server {
namespace {

std::string code_name(const char* name) {
  // "kWrongDim" -> "wrong_dim".
  std::string out;
  for (const char* p = name; *p != '\0'; ++p) {
    if (p == name && *p == 'k') continue;
    if (std::isupper(static_cast<unsigned char>(*p))) {
      if (!out.empty()) out += '_';
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(*p)));
    } else {
      out += *p;
    }
  }
  return out;
}

}  // namespace

http::ApiError to_api_error(const GraphError& e, const std::string& field) {
  switch (e.code()) {
    case GraphErrorCode::kUnknownNode:
      return {404, "not_found", e.what(), field};
    case GraphErrorCode::kDuplicateNode:
      return {409, "conflict", e.what(), field};
    default:  // to_string() gives snake_case names: "wrong_dim", "non_finite_pose", ...
      return {422, to_string(e.code()), e.what(), field};
  }
}

http::ApiError to_api_error(const DbError& e, const std::string& field) {
  switch (e.code()) {
    case DbErrorCode::kUnknownNode:
    case DbErrorCode::kUnknownGraph:
    case DbErrorCode::kUnknownSite:
      return {404, "not_found", e.what(), field};
    case DbErrorCode::kDuplicateNode:
    case DbErrorCode::kConstraint:
      return {409, "conflict", e.what(), field};
    case DbErrorCode::kWrongDim:
    case DbErrorCode::kNonFinitePose:
    case DbErrorCode::kNonFiniteEmbedding:
    case DbErrorCode::kZeroEmbedding:
    case DbErrorCode::kInvalidMap:
      return {422, code_name(to_string(e.code())), e.what(), field};
    default:
      return {503, "storage_unavailable", std::string("the write failed: ") + e.what(), field};
  }
}

}  // namespace vlpg::server
