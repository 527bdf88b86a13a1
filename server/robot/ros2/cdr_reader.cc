#include "server/robot/ros2/cdr_reader.h"

#include <algorithm>
#include <bit>
#include <cstring>

namespace vlpg::server::robot::ros2 {
namespace {

constexpr std::size_t kHeaderBytes = 4;

template <typename T>
T byte_swapped(T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  std::reverse(bytes, bytes + sizeof(T));
  std::memcpy(&value, bytes, sizeof(T));
  return value;
}

}  // namespace

CdrReader::CdrReader(std::string_view payload) {
  if (payload.size() < kHeaderBytes) {
    throw CdrError("CDR payload of " + std::to_string(payload.size()) +
                   " bytes is shorter than its 4-byte encapsulation header");
  }
  const auto kind = static_cast<unsigned char>(payload[1]);
  if (payload[0] != 0 || kind > 1) {
    throw CdrError("CDR encapsulation kind 0x" + std::to_string(payload[0]) + "/" +
                   std::to_string(kind) + " is not CDR_BE (0x0000) or CDR_LE (0x0001)");
  }
  little_endian_ = kind == 1;
  data_ = payload.substr(kHeaderBytes);
}

void CdrReader::align(std::size_t size) {
  offset_ = std::min(data_.size(), (offset_ + size - 1) / size * size);
}

const char* CdrReader::take(std::size_t size, const char* what) {
  if (size > remaining()) {
    throw CdrError("CDR payload ends at byte " + std::to_string(offset_ + kHeaderBytes) +
                   " where " + std::to_string(size) + " bytes of " + what + " were expected");
  }
  const char* p = data_.data() + offset_;
  offset_ += size;
  return p;
}

template <typename T>
T CdrReader::primitive(const char* what) {
  align(sizeof(T));
  T value;
  std::memcpy(&value, take(sizeof(T), what), sizeof(T));
  const bool host_little = std::endian::native == std::endian::little;
  return little_endian_ == host_little ? value : byte_swapped(value);
}

std::uint8_t CdrReader::u8() { return primitive<std::uint8_t>("a uint8"); }
std::int32_t CdrReader::i32() { return primitive<std::int32_t>("an int32"); }
std::uint32_t CdrReader::u32() { return primitive<std::uint32_t>("a uint32"); }
float CdrReader::f32() { return primitive<float>("a float32"); }
double CdrReader::f64() { return primitive<double>("a float64"); }

std::uint32_t CdrReader::sequence_length(std::size_t min_element_bytes) {
  const std::uint32_t n = u32();
  if (min_element_bytes > 0 && n > remaining() / min_element_bytes) {
    throw CdrError("CDR sequence of " + std::to_string(n) + " elements at byte " +
                   std::to_string(offset_ + kHeaderBytes) + " exceeds the " +
                   std::to_string(remaining()) + " bytes left");
  }
  return n;
}

std::string CdrReader::string() {
  const std::uint32_t n = sequence_length(1);  // Counts the terminating NUL.
  if (n == 0) return {};                       // Not what ROS writes, but harmless.
  const char* p = take(n, "a string");
  return std::string(p, n - 1);
}

std::string_view CdrReader::byte_sequence() {
  const std::uint32_t n = sequence_length(1);
  return {take(n, "a byte sequence"), n};
}

std::vector<double> CdrReader::f64_sequence() {
  const std::uint32_t n = sequence_length(sizeof(double));
  std::vector<double> values;
  values.reserve(n);
  for (std::uint32_t i = 0; i < n; ++i) values.push_back(f64());
  return values;
}

}  // namespace vlpg::server::robot::ros2
