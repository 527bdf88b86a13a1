// `vlpg-nav serve --robot ros2` against Foxglove's own WebSocket server playing a ROS 2 robot
// (ros2_robot.mjs: the simulator as `vlpg-nav sim-robot`, republished as ROS 2 topics in CDR).
// Checks: the service subscribes to the right topics; "view the stove" succeeds over /cmd_vel
// (TwistStamped, then Twist), every message it publishes decodes as its ROS type; a bridge
// restart mid-mission aborts the mission with a reason and the next one works; a wrong schema
// on /odom, a missing camera topic and a stale map -> odom transform are refused with a reason
// in /api/v1/robot. Prints the odometry -> cmd_vel latency (median, p99) and the bandwidth.
//   node tests/e2e/ros2/ros2_e2e.mjs build/server/vlpg-nav
import { spawn, spawnSync } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import readline from "node:readline";
import { Ros2Robot } from "./ros2_robot.mjs";

const cli = path.resolve(process.argv[2] ?? "build/server/vlpg-nav");
const here = path.dirname(new URL(import.meta.url).pathname);
const source = process.env.VLPG_SOURCE_DIR ?? path.resolve(here, "../../..");
const world = path.join(source, "server/worlds/two_bedroom_house");
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), "vlpg-ros2-e2e-"));
// 2x real time: at 4x the simulator's 0.5 s command watchdog is 125 ms of wall time, which a
// loaded CI machine overruns and the robot stalls between commands.
const rate = Number(process.env.VLPG_ROS2_E2E_RATE ?? 2);
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

let failures = 0;
function check(ok, what) {
  console.log(`${ok ? "ok  " : "FAIL"} ${what}`);
  if (!ok) failures += 1;
}

function spawnLogged(args, logName) {
  const child = spawn(cli, args, { stdio: ["ignore", "ignore", "pipe"] });
  const log = fs.createWriteStream(path.join(tmp, logName));
  child.lines = [];
  readline.createInterface({ input: child.stderr }).on("line", (line) => {
    log.write(`${line}\n`);
    child.lines.push(line);
  });
  child.on("exit", () => log.end());
  return child;
}

async function startServe(robot) {
  const serve = spawnLogged(["serve", "--port", "0", "--db", path.join(tmp, "graph.sqlite"), "--world", world,
                             "--web-root", path.join(source, "web"), "--robot", "ros2",
                             "--ros2-bridge", robot.bridgeUrl, "--ros2-detections-topic", "/vlpg/detections",
                             // Two cores shared with other suites stall the simulator for
                             // seconds at times (3.6 s seen); on a robot 1 s is already news.
                             "--ros2-odom-timeout-s", "10"],
                            "serve.log");
  const deadline = Date.now() + 60000;
  while (Date.now() < deadline) {
    for (const line of serve.lines) {
      try {
        const j = JSON.parse(line);
        if (j.msg === "listening") return { serve, base: `http://127.0.0.1:${j.port}` };
      } catch { /* not JSON */ }
    }
    if (serve.exitCode !== null) break;
    await sleep(100);
  }
  throw new Error(`serve did not start:\n${serve.lines.slice(-20).join("\n")}`);
}

async function getJson(url) {
  return (await fetch(url)).json();
}

async function waitFor(what, fn, timeoutMs) {
  const deadline = Date.now() + timeoutMs;
  let last;
  while (Date.now() < deadline) {
    last = await fn();
    if (last) return last;
    await sleep(100);
  }
  throw new Error(`timed out waiting for ${what}`);
}

const robotReady = (base) => waitFor("a ready ROS 2 robot", async () => {
  const s = await getJson(`${base}/api/v1/robot`);
  return s.connected && s.problem === null ? s : null;
}, 30000);

async function postMission(base, text, { whenReady = true } = {}) {
  if (whenReady) await robotReady(base);
  const r = await fetch(`${base}/api/v1/missions`, {
    method: "POST", headers: { "content-type": "application/json" }, body: JSON.stringify({ text }),
  });
  return { status: r.status, body: await r.json() };
}

const missionIn = (base, id, states, timeoutMs) => waitFor(`mission ${id} in ${states}`, async () => {
  const m = await getJson(`${base}/api/v1/missions/${id}`);
  return states.includes(m.state) ? m : null;
}, timeoutMs);

const logHas = (serve, msg) => serve.lines.some((l) => l.includes(msg));

function percentile(values, p) {
  const s = [...values].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor(p * s.length))];
}

async function main() {
  const survey = spawnSync(cli, ["survey", "--world", world, "--db", path.join(tmp, "graph.sqlite"), "--spacing", "0.7"],
                           { encoding: "utf8", timeout: 120000 });
  if (survey.status !== 0) throw new Error(`survey failed: ${survey.stderr}`);

  const robot = new Ros2Robot();
  await robot.start();
  const sim = spawnLogged(["sim-robot", "--connect", robot.robotLinkUrl, "--world", world, "--rate", String(rate)],
                          "sim-robot.log");
  const { serve, base } = await startServe(robot);
  try {
    const status = await robotReady(base);
    check(status.mode === "ros2", `GET /api/v1/robot says mode ros2 (${status.mode})`);
    const wanted = ["odom", "tf", "tfStatic", "map", "camera", "cameraInfo", "detections"];
    const subscribed = robot.subscribedKeys();
    check(wanted.every((k) => subscribed.includes(k)), `the service subscribed to ${subscribed.join(", ")}`);
    check(status.topics.every((t) => t.state === "subscribed"), "every topic is subscribed in /api/v1/robot");

    // 1. "View the stove" over /cmd_vel as TwistStamped (the base advertises that type).
    const t0 = performance.now();
    const bytes0 = new Map(robot.bytes);
    const first = await postMission(base, "view the stove");
    check(first.status === 202 || first.status === 201, `mission accepted (${first.status})`);
    const done = await missionIn(base, first.body.id, ["succeeded", "aborted", "failed", "canceled"], 240000);
    check(done.state === "succeeded", `"view the stove" over TwistStamped ${done.state} ${done.reason ?? ""}`);
    const seconds = (performance.now() - t0) / 1000;
    console.log(`longest gap between the simulator's odometry messages: ${robot.maxOdomGapMs?.toFixed(0)} ms`);
    const cmd = robot.received.filter((m) => m.topic === "/cmd_vel");
    check(cmd.length > 10 && cmd.every((m) => m.schemaName === "geometry_msgs/msg/TwistStamped"),
          `${cmd.length} /cmd_vel messages, all geometry_msgs/msg/TwistStamped`);
    check(cmd.every((m) => m.message.header.frame_id === "base_link" && Number.isFinite(m.message.twist.linear.x)),
          "each decodes (Foxglove's reader) with frame base_link and finite velocities");
    const targets = robot.received.filter((m) => m.topic === "/vlpg/detection_target");
    check(targets.some((m) => m.message.data === "stove"), "the detection target went out as std_msgs/String 'stove'");
    const lat = robot.latencies;
    check(lat.length > 10, `${lat.length} odometry -> cmd_vel pairs measured`);
    console.log(`latency odometry published -> cmd_vel received: median ${percentile(lat, 0.5).toFixed(2)} ms, ` +
                `p99 ${percentile(lat, 0.99).toFixed(2)} ms, max ${Math.max(...lat).toFixed(2)} ms (n=${lat.length}, ` +
                `sim-robot --rate ${rate})`);
    const lines = [];
    for (const [k, v] of robot.bytes) lines.push(`${k} ${(((v - (bytes0.get(k) ?? 0)) / seconds) / 1024).toFixed(1)} KiB/s`);
    console.log(`bandwidth robot -> service over ${seconds.toFixed(1)} s: ${lines.join(", ")}`);
    const s1 = await getJson(`${base}/api/v1/robot`);
    console.log(`bandwidth service -> robot: ${(s1.bytes_out / seconds / 1024).toFixed(2)} KiB/s ` +
                `(${s1.messages_out} messages in total)`);

    // 2. Bridge restart mid-mission: aborted with a reason, the next mission works (Twist now).
    const second = await postMission(base, "view the tv");
    await missionIn(base, second.body.id, ["executing"], 20000);
    await sleep(1000);
    robot.restartBridge({ cmdVelType: "geometry_msgs/msg/Twist" });
    const aborted = await missionIn(base, second.body.id, ["aborted", "succeeded", "failed"], 30000);
    check(aborted.state === "aborted" && /bridge|reconnected/.test(aborted.reason ?? ""),
          `a bridge restart aborted the mission: ${aborted.state} "${aborted.reason}"`);
    await robotReady(base);
    check(logHas(serve, "lost the ROS 2 bridge") && logHas(serve, "connected to the ROS 2 bridge"),
          "the log says the bridge was lost and reconnected");
    const before = robot.received.length;
    const third = await postMission(base, "view the stove");
    const thirdDone = await missionIn(base, third.body.id, ["succeeded", "aborted", "failed", "canceled"], 240000);
    check(thirdDone.state === "succeeded", `after the restart "view the stove" over Twist ${thirdDone.state} ${thirdDone.reason ?? ""}`);
    const twists = robot.received.slice(before).filter((m) => m.topic === "/cmd_vel");
    check(twists.length > 10 && twists.every((m) => m.schemaName === "geometry_msgs/msg/Twist"),
          `${twists.length} /cmd_vel messages, all geometry_msgs/msg/Twist`);

    // 2b. A Nav2 robot (it advertises /goal_pose): "view the stove" over goal_pose.
    robot.restartBridge({ nav2: true });
    const nav2Status = await robotReady(base);
    check(nav2Status.capabilities.includes("goal_pose") && !nav2Status.capabilities.includes("cmd_vel"),
          `with /goal_pose advertised the service drives by goal_pose (${nav2Status.capabilities})`);
    const goalsBefore = robot.received.length;
    const nav = await postMission(base, "view the stove");
    const navDone = await missionIn(base, nav.body.id, ["succeeded", "aborted", "failed", "canceled"], 300000);
    check(navDone.state === "succeeded", `"view the stove" over /goal_pose ${navDone.state} ${navDone.reason ?? ""}`);
    const goals = robot.received.slice(goalsBefore).filter((m) => m.topic === "/goal_pose");
    check(goals.length >= 1 && goals.every((m) => m.schemaName === "geometry_msgs/msg/PoseStamped" &&
                                                  m.message.header.frame_id === "map"),
          `${goals.length} /goal_pose messages, all geometry_msgs/msg/PoseStamped in map`);
    check(robot.received.slice(goalsBefore).every((m) => m.topic !== "/cmd_vel"),
          "no /cmd_vel from the service to a Nav2 robot");
    robot.restartBridge({});

    // 3. Stale TF mid-mission: the mission aborts naming the transform.
    const fourth = await postMission(base, "view the tv");
    await missionIn(base, fourth.body.id, ["executing"], 20000);
    robot.tfStopped = true;
    const stale = await missionIn(base, fourth.body.id, ["aborted", "succeeded", "failed"], 30000);
    check(stale.state === "aborted" && /stale/.test(stale.reason ?? ""),
          `stale map -> odom aborted the mission: "${stale.reason}"`);
    robot.tfStopped = false;

    // 4. A wrong schema on /odom: refused, named, logged; no mission starts.
    robot.restartBridge({ odomSchema: "geometry_msgs/msg/Twist" });
    const wrong = await waitFor("odom refused", async () => {
      const s = await getJson(`${base}/api/v1/robot`);
      return s.connected && s.topics.find((t) => t.role === "odometry").state === "wrong_schema" ? s : null;
    }, 20000);
    check(/\/odom is geometry_msgs\/msg\/Twist/.test(wrong.problem ?? ""), `problem: "${wrong.problem}"`);
    check(logHas(serve, "refused a topic of the wrong type"), "the log names the refused topic");
    const refused = await postMission(base, "view the stove", { whenReady: false });
    check(refused.status === 409 && refused.body.error?.code === "robot_unavailable" &&
          /\/odom is geometry_msgs/.test(refused.body.error?.message ?? ""),
          `a mission is refused while /odom has the wrong type: ${refused.status} "${refused.body.error?.message}"`);

    // 5. A missing camera topic: named in /api/v1/robot after the grace period, and logged.
    robot.restartBridge({ noCamera: true });
    const missing = await waitFor("camera missing", async () => {
      const s = await getJson(`${base}/api/v1/robot`);
      return s.connected && s.topics.find((t) => t.role === "camera").state === "missing" ? s : null;
    }, 20000);
    check(/does not advertise \/camera\/image_raw\/compressed/.test(missing.problem ?? ""), `problem: "${missing.problem}"`);
    check(logHas(serve, "the bridge does not advertise a topic"), "the log names the missing topic");

    // 6. TF frames missing altogether: named.
    robot.restartBridge({ noTf: true });
    const noTf = await waitFor("no transform", async () => {
      const s = await getJson(`${base}/api/v1/robot`);
      return s.connected && /no transform from map to odom/.test(s.problem ?? "") ? s : null;
    }, 20000);
    check(Boolean(noTf), `problem: "${noTf.problem}"`);
    check(robot.undecodable.length === 0,
          `every message the service published decoded as its advertised type ` +
          `(${robot.undecodable.length} did not${robot.undecodable.length ? `: ${JSON.stringify(robot.undecodable[0])}` : ""})`);
    check(robot.clientAdvertised.every((c) => c.encoding === "cdr"), "the service advertised only cdr channels");
  } finally {
    serve.kill("SIGTERM");
    sim.kill("SIGTERM");
    await robot.stop();
  }
  console.log(failures ? `${failures} check(s) failed; logs in ${tmp}` : `all checks passed; logs in ${tmp}`);
  process.exit(failures ? 1 : 0);
}

main().catch((e) => {
  console.error(e);
  console.error(`logs in ${tmp}`);
  process.exit(1);
});
