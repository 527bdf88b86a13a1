#include "server/http/api_error.h"

#include <nlohmann/json.hpp>
#include <utility>

namespace vlpg::server::http {

ApiError::ApiError(unsigned status, std::string code, const std::string& message, std::string field)
    : std::runtime_error(message),
      status_(status),
      code_(std::move(code)),
      message_(message),
      field_(std::move(field)) {}

HttpResponse error_response(unsigned status, const std::string& code, const std::string& message,
                            const std::string& field) {
  nlohmann::json error = {{"code", code}, {"message", message}};
  if (!field.empty()) error["field"] = field;
  return json_response(status, {{"error", error}});
}

HttpResponse error_response(const ApiError& e) {
  return error_response(e.status(), e.code(), e.message(), e.field());
}

}  // namespace vlpg::server::http
