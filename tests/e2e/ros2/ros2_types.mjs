// ROS 2 message types for the tests, all from Foxglove's own packages: definitions from
// @foxglove/rosmsg-msgs-common (ROS 2 Humble), schema text by @foxglove/rosmsg's stringify (the
// ros2msg text foxglove_bridge advertises), CDR by @foxglove/rosmsg2-serialization.
import { createRequire } from "node:module";
import path from "node:path";

const modules = process.env.VLPG_ROS2_NODE_MODULES ??
  path.join(path.dirname(new URL(import.meta.url).pathname), "node_modules");
const require = createRequire(path.join(modules, "noop.js"));
const { ros2humble } = require("@foxglove/rosmsg-msgs-common");
const { stringify } = require("@foxglove/rosmsg");
const { MessageReader, MessageWriter } = require("@foxglove/rosmsg2-serialization");

// "nav_msgs/msg/Odometry" -> "nav_msgs/Odometry", the key of the definitions table.
function key(schemaName) {
  return schemaName.replace("/msg/", "/");
}

// The root definition followed by every complex type it uses, once each.
export function definitionsOf(schemaName) {
  const out = [];
  const seen = new Set();
  const visit = (name) => {
    if (seen.has(name)) return;
    seen.add(name);
    const def = ros2humble[name];
    if (!def) throw new Error(`no ROS 2 definition of ${name}`);
    out.push(def);
    for (const field of def.definitions) {
      if (field.isComplex) visit(field.type);
    }
  };
  visit(key(schemaName));
  return out;
}

export function schemaText(schemaName) {
  return stringify(definitionsOf(schemaName));
}

const writers = new Map();
const readers = new Map();

export function writeCdr(schemaName, message) {
  if (!writers.has(schemaName)) writers.set(schemaName, new MessageWriter(definitionsOf(schemaName)));
  return writers.get(schemaName).writeMessage(message);
}

export function readCdr(schemaName, bytes) {
  if (!readers.has(schemaName)) readers.set(schemaName, new MessageReader(definitionsOf(schemaName)));
  return readers.get(schemaName).readMessage(bytes);
}

// A channel as foxglove_bridge advertises a ROS 2 topic.
export function ros2Channel(topic, schemaName) {
  return { topic, encoding: "cdr", schemaName, schema: schemaText(schemaName), schemaEncoding: "ros2msg" };
}
