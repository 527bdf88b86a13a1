#include "tests/fuzz/fuzz_util.h"

#include <unistd.h>

#include <nlohmann/json.hpp>
#include <system_error>

namespace vlpg::fuzz {

bool well_formed(const server::http::HttpResponse& response) {
  if (response.status < 200 || response.status > 599) return false;
  if (response.content_type != "application/json") return true;
  const nlohmann::json body = nlohmann::json::parse(response.body, nullptr, false);
  if (body.is_discarded()) return false;
  if (response.status < 400) return true;
  return body.is_object() && body.contains("error") && body["error"].is_object() &&
         body["error"].contains("code") && body["error"]["code"].is_string() &&
         body["error"].contains("message") && body["error"]["message"].is_string();
}

ScratchDir::ScratchDir()
    : path_(std::filesystem::temp_directory_path() / ("vlpg-fuzz-" + std::to_string(::getpid()))) {
  std::filesystem::create_directories(path_);
}

ScratchDir::~ScratchDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::filesystem::path ScratchDir::write(const std::string& name, std::string_view bytes) const {
  const std::filesystem::path file = path_ / name;
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  check(static_cast<bool>(out), "the scratch file can be written");
  return file;
}

}  // namespace vlpg::fuzz
