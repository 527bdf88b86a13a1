#ifndef VLPG_SERVER_ROBOT_ROS2_CDR_WRITER_H_
#define VLPG_SERVER_ROBOT_ROS2_CDR_WRITER_H_

#include <cstdint>
#include <string>
#include <string_view>

namespace vlpg::server::robot::ros2 {

// Writes XCDR1 little-endian plain CDR (encapsulation CDR_LE), the layout CdrReader reads and
// ROS 2's default middleware writes.
class CdrWriter {
 public:
  CdrWriter();

  void u8(std::uint8_t value);
  void i32(std::int32_t value);
  void u32(std::uint32_t value);
  void f64(double value);
  void string(std::string_view value);
  // The serialized message; the writer is spent afterwards.
  std::string take() { return std::move(bytes_); }

 private:
  template <typename T>
  void primitive(T value);

  std::string bytes_;
};

}  // namespace vlpg::server::robot::ros2

#endif  // VLPG_SERVER_ROBOT_ROS2_CDR_WRITER_H_
