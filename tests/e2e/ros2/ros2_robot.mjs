// A ROS 2 robot as foxglove_bridge shows it, played by Foxglove's own server implementation
// (FoxgloveServer from @foxglove/ws-protocol, clientPublish on, ros2msg schemas, CDR written
// and read by @foxglove/rosmsg2-serialization). The robot itself is `vlpg-nav sim-robot`: it
// connects to the small robot-link server here, whose odometry, map, frames and detections are
// republished as ROS topics, and /cmd_vel and the detection target go back to it as robot-link
// commands.
import { createRequire } from "node:module";
import http from "node:http";
import path from "node:path";
import { Nav2StandIn } from "./nav2_stand_in.mjs";
import { readCdr, ros2Channel, writeCdr } from "./ros2_types.mjs";

const modules = process.env.VLPG_ROS2_NODE_MODULES ??
  path.join(path.dirname(new URL(import.meta.url).pathname), "node_modules");
const require = createRequire(path.join(modules, "noop.js"));
const { FoxgloveServer } = require("@foxglove/ws-protocol");
const { WebSocketServer } = require("ws");

// The odom frame is offset from the map, as a localizer would find it, so a service that
// ignored TF would put the robot in the wrong place.
export const MAP_TO_ODOM = { x: 0.4, y: -0.3, theta: 0.15 };

const yawQuaternion = (theta) => ({ x: 0, y: 0, z: Math.sin(theta / 2), w: Math.cos(theta / 2) });
const yawOf = (q) => Math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z));
const toRosTime = (s) => ({ sec: Math.floor(s), nanosec: Math.round((s - Math.floor(s)) * 1e9) % 1000000000 });
const fromRosTime = (t) => t.sec + t.nanosec * 1e-9;
// Odometry and the TwistStamped the service computed from it carry the same stamp, to the us.
const stampKey = (t) => Math.round(fromRosTime(t) * 1e6);
// 'p' (in the map) expressed in the odom frame.
function mapToOdom(p) {
  const dx = p.x - MAP_TO_ODOM.x;
  const dy = p.y - MAP_TO_ODOM.y;
  const c = Math.cos(-MAP_TO_ODOM.theta);
  const s = Math.sin(-MAP_TO_ODOM.theta);
  return { x: c * dx - s * dy, y: s * dx + c * dy, theta: p.theta - MAP_TO_ODOM.theta };
}
const rosPose = (p) => ({ position: { x: p.x, y: p.y, z: 0 }, orientation: yawQuaternion(p.theta) });

async function listen(server) {
  await new Promise((resolve) => server.listen(0, "127.0.0.1", resolve));
  return server.address().port;
}

export class Ros2Robot {
  // faults: { odomSchema: "geometry_msgs/msg/Twist" (advertise /odom as another type),
  //           noCamera: true, noTf: true (publish no map -> odom), cmdVelType,
  //           nav2: true (a Nav2 robot: /goal_pose is advertised and driven to) }.
  constructor() {
    this.cmdVelType = "geometry_msgs/msg/TwistStamped";
    this.faults = {};
    this.latched = new Map();  // topic -> last payload, resent on subscription (transient local).
    this.odomSentAt = new Map();  // odometry stamp (ns) -> wall ms it was published.
    this.latencies = [];  // ms from an odometry to the cmd_vel stamped with it.
    this.bytes = new Map();  // topic -> bytes published.
    this.received = [];  // {topic, schemaName, message} of every client message, decoded.
    this.subscribedTopics = new Set();
    this.undecodable = [];  // Client messages Foxglove's reader could not decode as their type.
    this.clientAdvertised = [];
    this.detectTarget = null;
    this.tfStopped = false;
    this.nav = new Nav2StandIn();
  }

  // The robot-link side (sim-robot connects here) and the Foxglove side (the service).
  async start() {
    this.linkHttp = http.createServer();
    this.linkWss = new WebSocketServer({ server: this.linkHttp, path: "/api/v1/robot" });
    this.linkWss.on("connection", (ws) => this.#onRobot(ws));
    this.linkPort = await listen(this.linkHttp);
    this.foxHttp = http.createServer();
    this.foxPort = await listen(this.foxHttp);
    this.#startBridge();
  }

  get robotLinkUrl() {
    return `ws://127.0.0.1:${this.linkPort}/api/v1/robot`;
  }
  get bridgeUrl() {
    return `ws://127.0.0.1:${this.foxPort}`;
  }

  // A new FoxgloveServer on the same port, with 'faults': what restarting foxglove_bridge (or
  // the robot's launch file) looks like to the service.
  restartBridge(faults = {}) {
    this.#stopBridge();
    this.faults = faults;
    this.#startBridge();
  }

  #stopBridge() {
    for (const client of this.foxWss.clients) client.terminate();
    this.foxWss.close();
  }

  #startBridge() {
    const server = new FoxgloveServer({
      name: "ros2-e2e-robot",
      capabilities: ["clientPublish"],
      supportedEncodings: ["cdr"],
    });
    this.fox = server;
    this.foxWss = new WebSocketServer({
      server: this.foxHttp,
      handleProtocols: (protocols) => server.handleProtocols(protocols),
    });
    this.foxWss.on("connection", (conn, req) =>
      server.handleConnection(conn, `${req.socket.remoteAddress}:${req.socket.remotePort}`));
    server.on("error", (e) => console.error("FoxgloveServer error:", e));
    const f = this.faults;
    const add = (topic, type) => server.addChannel(ros2Channel(topic, type));
    this.channels = {
      odom: add("/odom", f.odomSchema ?? "nav_msgs/msg/Odometry"),
      tf: add("/tf", "tf2_msgs/msg/TFMessage"),
      tfStatic: add("/tf_static", "tf2_msgs/msg/TFMessage"),
      map: add("/map", "nav_msgs/msg/OccupancyGrid"),
      camera: f.noCamera ? null : add("/camera/image_raw/compressed", "sensor_msgs/msg/CompressedImage"),
      cameraInfo: add("/camera/camera_info", "sensor_msgs/msg/CameraInfo"),
      detections: add("/vlpg/detections", "std_msgs/msg/String"),
      // The base listens on /cmd_vel (foxglove_bridge advertises subscribed topics too).
      cmdVel: add("/cmd_vel", f.cmdVelType ?? this.cmdVelType),
      // bt_navigator subscribes to /goal_pose on a Nav2 robot.
      goal: f.nav2 ? add("/goal_pose", "geometry_msgs/msg/PoseStamped") : null,
    };
    this.topicById = new Map();
    for (const [key, id] of Object.entries(this.channels)) {
      if (id !== null) this.topicById.set(id, key);
    }
    this.subscribed = new Set();
    this.clientChannels = new Map();
    server.on("subscribe", (id) => {
      this.subscribed.add(id);
      this.subscribedTopics.add(id);
      const latched = this.latched.get(this.topicById.get(id));
      if (latched) server.sendMessage(id, BigInt(Date.now()) * 1000000n, latched);
    });
    server.on("unsubscribe", (id) => this.subscribed.delete(id));
    server.on("advertise", (c) => {
      this.clientChannels.set(c.id, c);
      this.clientAdvertised.push({ topic: c.topic, schemaName: c.schemaName, encoding: c.encoding });
    });
    server.on("message", ({ channel, data }) => this.#onClientMessage(channel, data));
  }

  subscribedKeys() {
    return [...this.subscribed].map((id) => this.topicById.get(id));
  }

  #publish(key, schemaName, message, { latch = false, stampNs } = {}) {
    const id = this.channels[key];
    if (id === null || id === undefined) return;
    const bytes = writeCdr(schemaName, message);
    if (latch) this.latched.set(key, bytes);
    this.bytes.set(key, (this.bytes.get(key) ?? 0) + bytes.byteLength);
    if (this.subscribed.has(id)) this.fox.sendMessage(id, stampNs ?? BigInt(Date.now()) * 1000000n, bytes);
  }

  #onClientMessage(channel, data) {
    const schemaName = channel.schemaName;
    let message;
    try {
      message = readCdr(schemaName, new Uint8Array(data.buffer, data.byteOffset, data.byteLength));
    } catch (e) {
      this.undecodable.push({ topic: channel.topic, schemaName, error: String(e) });
      return;
    }
    this.received.push({ topic: channel.topic, schemaName, message });
    if (this.received.length > 20000) this.received.splice(0, 10000);
    if (channel.topic === "/cmd_vel") {
      const twist = schemaName.endsWith("TwistStamped") ? message.twist : message;
      if (schemaName.endsWith("TwistStamped")) {
        const key = stampKey(message.header.stamp);
        const sent = this.odomSentAt.get(key);
        if (sent !== undefined) {
          this.latencies.push(performance.now() - sent);
          this.odomSentAt.delete(key);  // The first command an odometry caused.
        }
      }
      this.#toRobot({ op: "cmd_vel", linear: twist.linear, angular: twist.angular });
    } else if (channel.topic === "/goal_pose" && this.faults.nav2) {
      const p = message.pose;
      this.nav.setGoal({ x: p.position.x, y: p.position.y, theta: yawOf(p.orientation) }, this.truth);
    } else if (channel.topic === "/vlpg/detection_target") {
      this.detectTarget = message.data;
      this.#toRobot({ op: "detect", object: message.data || null });
    }
  }

  #toRobot(message) {
    if (this.robot && this.robot.readyState === 1) this.robot.send(JSON.stringify(message));
  }

  #onRobot(ws) {
    this.robot = ws;
    ws.on("message", (raw) => {
      const m = JSON.parse(raw.toString());
      if (m.op === "hello") {
        ws.send(JSON.stringify({ op: "welcome", session: 1, protocol: 1, control_period: 0.1 }));
        if (this.detectTarget) this.#toRobot({ op: "detect", object: this.detectTarget });
      } else if (m.op === "map") {
        this.#onMap(m);
      } else if (m.op === "odometry") {
        this.#onOdometry(m);
      } else if (m.op === "frame") {
        this.#publish("camera", "sensor_msgs/msg/CompressedImage", {
          header: { stamp: m.header.stamp, frame_id: "base_link" }, format: "jpeg",
          data: Buffer.from(m.data, "base64"),
        });
      } else if (m.op === "detection") {
        // The robot link's detection message, verbatim, as the service's detections topic reads it.
        this.#publish("detections", "std_msgs/msg/String", { data: JSON.stringify(m) });
      }
    });
  }

  #onMap(m) {
    const g = m.map;
    this.nav.setMap(g);
    this.#publish("map", "nav_msgs/msg/OccupancyGrid", {
      header: { stamp: m.header.stamp, frame_id: "map" },
      info: { map_load_time: m.header.stamp, resolution: g.resolution, width: g.width, height: g.height,
              origin: rosPose(g.origin) },
      data: new Int8Array(Buffer.from(g.data, "base64")),
    }, { latch: true });
    this.#publish("tfStatic", "tf2_msgs/msg/TFMessage", { transforms: [] }, { latch: true });
    this.#publish("cameraInfo", "sensor_msgs/msg/CameraInfo", {
      header: { stamp: m.header.stamp, frame_id: "base_link" }, height: 240, width: 320,
      distortion_model: "plumb_bob", d: [0, 0, 0, 0, 0], k: [277, 0, 160, 0, 277, 120, 0, 0, 1],
      r: [1, 0, 0, 0, 1, 0, 0, 0, 1], p: [277, 0, 160, 0, 0, 277, 120, 0, 0, 0, 1, 0],
      binning_x: 0, binning_y: 0, roi: { x_offset: 0, y_offset: 0, height: 0, width: 0, do_rectify: false },
    }, { latch: true });
  }

  #onOdometry(m) {
    const stamp = m.header.stamp;
    const inMap = { x: m.pose.position.x, y: m.pose.position.y, theta: yawOf(m.pose.orientation) };
    const inOdom = mapToOdom(inMap);
    const now = performance.now();
    if (this.lastOdomWall !== undefined) this.maxOdomGapMs = Math.max(this.maxOdomGapMs ?? 0, now - this.lastOdomWall);
    this.lastOdomWall = now;
    this.lastStamp = fromRosTime(stamp);
    this.truth = inMap;
    if (this.faults.nav2) {
      const c = this.nav.command(inMap);
      if (c) this.#toRobot({ op: "cmd_vel", linear: { x: c.v, y: 0, z: 0 }, angular: { x: 0, y: 0, z: c.w } });
    }
    if (!this.faults.noTf && !this.tfStopped) {
      this.#publish("tf", "tf2_msgs/msg/TFMessage", { transforms: [{
        header: { stamp, frame_id: "map" }, child_frame_id: "odom",
        transform: { translation: { x: MAP_TO_ODOM.x, y: MAP_TO_ODOM.y, z: 0 },
                     rotation: yawQuaternion(MAP_TO_ODOM.theta) },
      }] });
    }
    const zero = Array(36).fill(0);
    const odom = {
      header: { stamp, frame_id: "odom" }, child_frame_id: "base_link",
      pose: { pose: rosPose(inOdom), covariance: zero },
      twist: { twist: m.twist, covariance: zero },
    };
    if (this.faults.odomSchema) {
      this.#publish("odom", this.faults.odomSchema, m.twist);
      return;
    }
    this.odomSentAt.set(stampKey(stamp), performance.now());
    if (this.odomSentAt.size > 1000) this.odomSentAt.delete(this.odomSentAt.keys().next().value);
    this.#publish("odom", "nav_msgs/msg/Odometry", odom);
  }

  async stop() {
    this.#stopBridge();
    for (const c of this.linkWss.clients) c.terminate();
    this.linkWss.close();
    await Promise.all([new Promise((r) => this.linkHttp.close(r)), new Promise((r) => this.foxHttp.close(r))]);
  }
}
