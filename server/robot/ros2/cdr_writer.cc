#include "server/robot/ros2/cdr_writer.h"

#include <bit>
#include <cstring>

namespace vlpg::server::robot::ros2 {
namespace {

constexpr std::size_t kHeaderBytes = 4;

}  // namespace

CdrWriter::CdrWriter() : bytes_("\x00\x01\x00\x00", kHeaderBytes) {
  static_assert(std::endian::native == std::endian::little, "CdrWriter writes host order as LE");
}

template <typename T>
void CdrWriter::primitive(T value) {
  const std::size_t offset = bytes_.size() - kHeaderBytes;
  bytes_.append((sizeof(T) - offset % sizeof(T)) % sizeof(T), '\0');
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  bytes_.append(raw, sizeof(T));
}

void CdrWriter::u8(std::uint8_t value) { primitive(value); }
void CdrWriter::i32(std::int32_t value) { primitive(value); }
void CdrWriter::u32(std::uint32_t value) { primitive(value); }
void CdrWriter::f64(double value) { primitive(value); }

void CdrWriter::string(std::string_view value) {
  u32(static_cast<std::uint32_t>(value.size() + 1));
  bytes_.append(value);
  bytes_.push_back('\0');
}

}  // namespace vlpg::server::robot::ros2
