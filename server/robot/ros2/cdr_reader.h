#ifndef VLPG_SERVER_ROBOT_ROS2_CDR_READER_H_
#define VLPG_SERVER_ROBOT_ROS2_CDR_READER_H_

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace vlpg::server::robot::ros2 {

// A CDR payload that does not hold the message it should: too short, a bad encapsulation
// header, a length beyond the bytes left. The message names the offset and what was read.
class CdrError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads a ROS 2 message serialized as XCDR1 plain CDR (what rmw_fastrtps and foxglove_bridge
// carry): the 4-byte encapsulation header (CDR_BE 0x0000 or CDR_LE 0x0001, options ignored),
// then primitives aligned to their size from the end of that header. Every read is bounds
// checked, and sequence lengths are checked against the bytes left before anything is
// allocated, so a hostile length cannot make a large allocation.
class CdrReader {
 public:
  // 'payload' must outlive the reader. Throws CdrError for a short or unknown header.
  explicit CdrReader(std::string_view payload);

  std::uint8_t u8();
  bool boolean() { return u8() != 0; }
  std::int32_t i32();
  std::uint32_t u32();
  float f32();
  double f64();
  std::string string();
  // A sequence<uint8> / sequence<int8>: its uint32 length, then the bytes.
  std::string_view byte_sequence();
  std::vector<double> f64_sequence();
  // A sequence's uint32 element count, checked against 'min_element_bytes' per element.
  std::uint32_t sequence_length(std::size_t min_element_bytes);
  std::size_t offset() const { return offset_; }
  std::size_t remaining() const { return data_.size() - offset_; }

 private:
  void align(std::size_t size);
  const char* take(std::size_t size, const char* what);
  template <typename T>
  T primitive(const char* what);

  std::string_view data_;  // After the encapsulation header.
  std::size_t offset_ = 0;
  bool little_endian_ = true;
};

}  // namespace vlpg::server::robot::ros2

#endif  // VLPG_SERVER_ROBOT_ROS2_CDR_READER_H_
