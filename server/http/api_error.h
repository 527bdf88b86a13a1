#ifndef VLPG_SERVER_HTTP_API_ERROR_H_
#define VLPG_SERVER_HTTP_API_ERROR_H_

#include <stdexcept>
#include <string>

#include "server/http/http_types.h"

namespace vlpg::server::http {

// An expected request failure that becomes the response
// {"error": {"code": 'code', "message": message(), "field": 'field'}} with HTTP 'status'.
// Handlers throw it synchronously; the router turns it into a response, so it never
// leaves the request's dispatch.
class ApiError : public std::runtime_error {
 public:
  ApiError(unsigned status, std::string code, const std::string& message, std::string field = "");

  unsigned status() const { return status_; }
  const std::string& code() const { return code_; }
  // The whole message: what() is a C string and stops at a NUL byte an echoed input may hold.
  const std::string& message() const { return message_; }
  const std::string& field() const { return field_; }

 private:
  unsigned status_;
  std::string code_;
  std::string message_;
  std::string field_;
};

// The error response for 'status', 'code', 'message' and 'field' ("field" omitted when empty).
// Safe for any bytes: invalid UTF-8 (an echoed path or query) becomes U+FFFD, never an exception.
HttpResponse error_response(unsigned status, const std::string& code, const std::string& message,
                            const std::string& field = "");
HttpResponse error_response(const ApiError& e);

}  // namespace vlpg::server::http

#endif  // VLPG_SERVER_HTTP_API_ERROR_H_
