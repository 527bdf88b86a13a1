// Writes the golden CDR files of tests/server/robot/ros2/golden with Foxglove's ROS 2
// serializer: one message of each type the service reads or writes, with the values
// tests/server/robot/ros2/ros2_codec_test.cc expects. Run after `npm ci` here:
//   node tests/e2e/ros2/make_cdr_golden.mjs
import fs from "node:fs";
import path from "node:path";
import { writeCdr } from "./ros2_types.mjs";

const out = path.join(path.dirname(new URL(import.meta.url).pathname), "../../server/robot/ros2/golden");
fs.mkdirSync(out, { recursive: true });

const header = (sec, frame) => ({ stamp: { sec, nanosec: 250000000 }, frame_id: frame });
const covariance = Array.from({ length: 36 }, (_, i) => i * 0.5);
// yaw 0.5 rad about z.
const q = { x: 0, y: 0, z: Math.sin(0.25), w: Math.cos(0.25) };

const golden = {
  odometry: ["nav_msgs/msg/Odometry", {
    header: header(12, "odom"), child_frame_id: "base_link",
    pose: { pose: { position: { x: 1.5, y: -2.25, z: 0 }, orientation: q }, covariance },
    twist: { twist: { linear: { x: 0.3, y: 0, z: 0 }, angular: { x: 0, y: 0, z: -0.4 } }, covariance },
  }],
  tf_message: ["tf2_msgs/msg/TFMessage", {
    transforms: [
      { header: header(7, "map"), child_frame_id: "odom",
        transform: { translation: { x: 0.5, y: 0.25, z: 0 }, rotation: q } },
      { header: header(7, "odom"), child_frame_id: "base_link",
        transform: { translation: { x: -1, y: 2, z: 0.1 }, rotation: { x: 0, y: 0, z: 0, w: 1 } } },
    ],
  }],
  occupancy_grid: ["nav_msgs/msg/OccupancyGrid", {
    header: header(3, "map"),
    info: { map_load_time: { sec: 2, nanosec: 5 }, resolution: 0.05, width: 3, height: 2,
            origin: { position: { x: -10, y: -5, z: 0 }, orientation: { x: 0, y: 0, z: 0, w: 1 } } },
    data: new Int8Array([-1, 0, 100, 50, 0, -1]),
  }],
  compressed_image: ["sensor_msgs/msg/CompressedImage", {
    header: header(4, "camera"), format: "jpeg", data: new Uint8Array([0xff, 0xd8, 0xff, 0xd9, 7]),
  }],
  image: ["sensor_msgs/msg/Image", {
    header: header(5, "camera"), height: 1, width: 2, encoding: "rgb8", is_bigendian: 0, step: 6,
    data: new Uint8Array([255, 0, 0, 0, 0, 255]),
  }],
  camera_info: ["sensor_msgs/msg/CameraInfo", {
    header: header(6, "camera"), height: 240, width: 320, distortion_model: "plumb_bob",
    d: [0.1, -0.2, 0, 0, 0.05], k: [277, 0, 160, 0, 277, 120, 0, 0, 1],
    r: [1, 0, 0, 0, 1, 0, 0, 0, 1], p: [277, 0, 160, 0, 0, 277, 120, 0, 0, 0, 1, 0],
    binning_x: 0, binning_y: 0, roi: { x_offset: 0, y_offset: 0, height: 0, width: 0, do_rectify: false },
  }],
  twist: ["geometry_msgs/msg/Twist", { linear: { x: 0.25, y: 0, z: 0 }, angular: { x: 0, y: 0, z: 0.75 } }],
  twist_stamped: ["geometry_msgs/msg/TwistStamped", {
    header: header(9, "base_link"), twist: { linear: { x: -0.1, y: 0, z: 0 }, angular: { x: 0, y: 0, z: 1.5 } },
  }],
  pose_stamped: ["geometry_msgs/msg/PoseStamped", {
    header: header(10, "map"), pose: { position: { x: 3, y: 4, z: 0 }, orientation: q },
  }],
  string: ["std_msgs/msg/String", { data: "stove" }],
};

for (const [name, [schema, message]] of Object.entries(golden)) {
  fs.writeFileSync(path.join(out, `${name}.cdr`), writeCdr(schema, message));
}
console.log(`wrote ${Object.keys(golden).length} golden CDR files to ${out}`);
