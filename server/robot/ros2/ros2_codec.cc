#include "server/robot/ros2/ros2_codec.h"

#include "server/robot/ros2/cdr_writer.h"

namespace vlpg::server::robot::ros2 {
namespace {

constexpr int kCovarianceValues = 36;  // float64[36] of PoseWithCovariance / TwistWithCovariance.

Time read_time(CdrReader& r) {
  Time t;
  t.sec = r.i32();
  t.nanosec = r.u32();
  return t;
}

Header read_header(CdrReader& r) {
  Header h;
  h.stamp = read_time(r);
  h.frame_id = r.string();
  return h;
}

Vector3 read_vector3(CdrReader& r) {
  Vector3 v;
  v.x = r.f64();
  v.y = r.f64();
  v.z = r.f64();
  return v;
}

Quaternion read_quaternion(CdrReader& r) {
  Quaternion q;
  q.x = r.f64();
  q.y = r.f64();
  q.z = r.f64();
  q.w = r.f64();
  return q;
}

Pose read_pose(CdrReader& r) {
  Pose p;
  p.position = read_vector3(r);
  p.orientation = read_quaternion(r);
  return p;
}

Twist read_twist(CdrReader& r) {
  Twist t;
  t.linear = read_vector3(r);
  t.angular = read_vector3(r);
  return t;
}

void skip_covariance(CdrReader& r) {
  for (int i = 0; i < kCovarianceValues; ++i) r.f64();
}

TransformStamped read_transform_stamped(CdrReader& r) {
  TransformStamped t;
  t.header = read_header(r);
  t.child_frame_id = r.string();
  t.translation = read_vector3(r);
  t.rotation = read_quaternion(r);
  return t;
}

void write_header(CdrWriter& w, const Header& h) {
  w.i32(h.stamp.sec);
  w.u32(h.stamp.nanosec);
  w.string(h.frame_id);
}

void write_vector3(CdrWriter& w, const Vector3& v) {
  w.f64(v.x);
  w.f64(v.y);
  w.f64(v.z);
}

void write_twist(CdrWriter& w, const Twist& t) {
  write_vector3(w, t.linear);
  write_vector3(w, t.angular);
}

void write_pose(CdrWriter& w, const Pose& p) {
  write_vector3(w, p.position);
  w.f64(p.orientation.x);
  w.f64(p.orientation.y);
  w.f64(p.orientation.z);
  w.f64(p.orientation.w);
}

}  // namespace

Odometry decode_odometry(std::string_view cdr) {
  CdrReader r(cdr);
  Odometry m;
  m.header = read_header(r);
  m.child_frame_id = r.string();
  m.pose = read_pose(r);
  skip_covariance(r);
  m.twist = read_twist(r);
  skip_covariance(r);
  return m;
}

TfMessage decode_tf_message(std::string_view cdr) {
  CdrReader r(cdr);
  TfMessage m;
  // A TransformStamped takes at least 8 (stamp) + 2 x 5 (strings) + 56 (doubles) bytes.
  const std::uint32_t n = r.sequence_length(74);
  m.transforms.reserve(n);
  for (std::uint32_t i = 0; i < n; ++i) m.transforms.push_back(read_transform_stamped(r));
  return m;
}

OccupancyGridMessage decode_occupancy_grid(std::string_view cdr) {
  CdrReader r(cdr);
  OccupancyGridMessage m;
  m.header = read_header(r);
  m.map_load_time = read_time(r);
  m.resolution = r.f32();
  m.width = r.u32();
  m.height = r.u32();
  m.origin = read_pose(r);
  m.data = std::string(r.byte_sequence());
  return m;
}

CompressedImage decode_compressed_image(std::string_view cdr) {
  CdrReader r(cdr);
  CompressedImage m;
  m.header = read_header(r);
  m.format = r.string();
  m.data = std::string(r.byte_sequence());
  return m;
}

Image decode_image(std::string_view cdr) {
  CdrReader r(cdr);
  Image m;
  m.header = read_header(r);
  m.height = r.u32();
  m.width = r.u32();
  m.encoding = r.string();
  m.is_bigendian = r.u8();
  m.step = r.u32();
  m.data = std::string(r.byte_sequence());
  return m;
}

CameraInfo decode_camera_info(std::string_view cdr) {
  CdrReader r(cdr);
  CameraInfo m;
  m.header = read_header(r);
  m.height = r.u32();
  m.width = r.u32();
  m.distortion_model = r.string();
  m.d = r.f64_sequence();
  for (double& k : m.k) k = r.f64();
  return m;  // r, p, binning and roi follow; the centering needs only k.
}

Twist decode_twist(std::string_view cdr) {
  CdrReader r(cdr);
  return read_twist(r);
}

TwistStamped decode_twist_stamped(std::string_view cdr) {
  CdrReader r(cdr);
  TwistStamped m;
  m.header = read_header(r);
  m.twist = read_twist(r);
  return m;
}

PoseStamped decode_pose_stamped(std::string_view cdr) {
  CdrReader r(cdr);
  PoseStamped m;
  m.header = read_header(r);
  m.pose = read_pose(r);
  return m;
}

String decode_string(std::string_view cdr) {
  CdrReader r(cdr);
  return {r.string()};
}

std::string encode(const Twist& message) {
  CdrWriter w;
  write_twist(w, message);
  return w.take();
}

std::string encode(const TwistStamped& message) {
  CdrWriter w;
  write_header(w, message.header);
  write_twist(w, message.twist);
  return w.take();
}

std::string encode(const PoseStamped& message) {
  CdrWriter w;
  write_header(w, message.header);
  write_pose(w, message.pose);
  return w.take();
}

std::string encode(const String& message) {
  CdrWriter w;
  w.string(message.data);
  return w.take();
}

}  // namespace vlpg::server::robot::ros2
