// The Foxglove WebSocket endpoint of `vlpg-nav serve`, tested with Foxglove's own client
// (@foxglove/ws-protocol's FoxgloveClient) and schemas (@foxglove/schemas' JSON Schemas):
// handshake, every advertised channel subscribed and every message validated during a "view
// the stove" mission (and a displaced-object mission for the probability map), unsubscribe,
// malformed client messages, the subprotocol check and shutdown. Prints bytes/s per channel.
//
//   node tests/foxglove/foxglove_test.mjs PATH_TO_VLPG_NAV
//
// Environment: VLPG_SOURCE_DIR (the repository, default ../.. of this file),
// VLPG_FOXGLOVE_NODE_MODULES (where `npm ci` put the packages, default ./node_modules),
// VLPG_FOXGLOVE_SERVE_ARGS (extra serve flags, default "--sim-rate 1": the default rates, so
// the bandwidth table holds the figures a user sees).

import fs from 'node:fs';
import {createRequire} from 'node:module';
import os from 'node:os';
import path from 'node:path';

import {Checks} from '../e2e/checks.mjs';
import {ServerProcess, defaultPaths, seedGraph, worldWithObjectMoved} from '../e2e/server.mjs';

const here = path.dirname(new URL(import.meta.url).pathname);
const cli = process.argv[2] || process.env.VLPG_CLI_PATH;
if (!cli || !fs.existsSync(cli)) {
  console.error('usage: node foxglove_test.mjs PATH_TO_VLPG_NAV (or set VLPG_CLI_PATH)');
  process.exit(2);
}
const modules = process.env.VLPG_FOXGLOVE_NODE_MODULES || path.join(here, 'node_modules');
const load = createRequire(path.join(modules, 'noop.js'));
const {FoxgloveClient} = load('@foxglove/ws-protocol');
const publishedSchemas = load('@foxglove/schemas/jsonschema');
const Ajv = load('ajv');
const WebSocket = load('ws');

const serveArgs = (process.env.VLPG_FOXGLOVE_SERVE_ARGS ?? '--sim-rate 1').split(' ').filter(Boolean);
const missionTimeoutMs = Number(process.env.VLPG_FOXGLOVE_MISSION_TIMEOUT_S || 300) * 1000;
const paths = defaultPaths();
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'vlpg-foxglove-'));
const checks = new Checks();
const ajv = new Ajv({strict: false, allErrors: true});
const decoder = new TextDecoder();
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
let server = null;

const watchdog = setTimeout(() => {
  console.error('foxglove_test: overall timeout; stopping');
  cleanup().finally(() => process.exit(1));
}, 840000);

async function cleanup() {
  if (server) await server.stop().catch(() => {});
  fs.rmSync(tmp, {recursive: true, force: true});
}

async function waitFor(predicate, timeoutMs, what) {
  const end = Date.now() + timeoutMs;
  while (Date.now() < end) {
    if (predicate()) return;
    await sleep(50);
  }
  throw new Error(`timed out after ${timeoutMs} ms waiting for ${what}`);
}

// A FoxgloveClient on its own `ws` socket (kept, to send raw frames) that records everything.
class Recorder {
  constructor(url) {
    this.ws = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
    this.client = new FoxgloveClient({ws: this.ws});
    this.serverInfo = null;
    this.channels = [];
    this.statuses = [];
    this.errors = [];
    this.closed = null;
    this.bySubscription = new Map();  // subscription id -> channel
    this.stats = new Map();           // topic -> {count, bytes, messages[]}
    this.client.on('serverInfo', (info) => { this.serverInfo = info; });
    this.client.on('advertise', (channels) => { this.channels.push(...channels); });
    this.client.on('status', (s) => this.statuses.push(s));
    this.client.on('error', (e) => this.errors.push(e));
    this.client.on('close', (e) => { this.closed = {code: e.code, reason: e.reason}; });
    this.client.on('message', (m) => this.onMessage(m));
  }

  opened() {
    return waitFor(() => this.serverInfo && this.channels.length > 0, 10000, 'serverInfo and advertise');
  }

  onMessage({subscriptionId, timestamp, data}) {
    const channel = this.bySubscription.get(subscriptionId);
    if (!channel) {
      this.errors.push(new Error(`message for unknown subscription ${subscriptionId}`));
      return;
    }
    const s = this.stat(channel.topic);
    s.count += 1;
    s.bytes += data.byteLength + 13;  // The Message Data header: opcode, subscription, time.
    s.last = {timestamp, message: JSON.parse(decoder.decode(data)), at: Date.now()};
    if (s.keep) s.messages.push(s.last);
  }

  stat(topic) {
    if (!this.stats.has(topic)) this.stats.set(topic, {count: 0, bytes: 0, messages: [], keep: true, last: null});
    return this.stats.get(topic);
  }

  subscribe(channel) {
    const id = this.client.subscribe(channel.id);
    this.bySubscription.set(id, channel);
    return id;
  }

  total() {
    let n = 0;
    for (const s of this.stats.values()) n += s.count;
    return n;
  }
}

function channelOf(rec, topic) {
  const c = rec.channels.find((ch) => ch.topic === topic);
  if (!c) throw new Error(`channel ${topic} is not advertised`);
  return c;
}

// The JSON Schema subset the Foxglove app turns into message definitions (what its JSON Schema
// parser accepts): every object has "properties", every field one "type" or a oneOf of numeric
// constants, arrays have typed items, strings no contentEncoding but base64. Null when 'schema'
// is in it, else what is not.
function notFoxgloveParsable(schema, where) {
  if (schema.type !== 'object' || typeof schema.properties !== 'object') {
    return `${where}: an object needs "type": "object" and "properties"`;
  }
  for (const [name, field] of Object.entries(schema.properties)) {
    const at = `${where}.${name}`;
    if (Array.isArray(field.oneOf)) {
      if (!field.oneOf.every((a) => typeof a.const === 'number')) return `${at}: oneOf of non-numbers`;
      continue;
    }
    const problem = fieldNotParsable(field, at);
    if (problem) return problem;
  }
  return null;
}

function fieldNotParsable(field, at) {
  const plain = (t) => ['boolean', 'number', 'integer'].includes(t);
  switch (field.type) {
    case 'object':
      return notFoxgloveParsable(field, at);
    case 'string':
      return [undefined, 'base64'].includes(field.contentEncoding) ? null : `${at}: contentEncoding ${field.contentEncoding}`;
    case 'array': {
      const item = field.items || {};
      if (item.type === 'object') return notFoxgloveParsable(item, `${at}[]`);
      if (plain(item.type) || (item.type === 'string' && item.contentEncoding === undefined)) return null;
      return `${at}[]: item type ${JSON.stringify(item.type)}`;
    }
    default:
      return plain(field.type) ? null : `${at}: type ${JSON.stringify(field.type)}`;
  }
}

// Validators per schema name: the published one for foxglove.*, the advertised one always.
function validators(channels) {
  const out = new Map();
  for (const c of channels) {
    const advertised = ajv.compile(JSON.parse(c.schema));
    const name = c.schemaName.startsWith('foxglove.') ? c.schemaName.slice('foxglove.'.length) : null;
    const published = name ? ajv.compile(publishedSchemas[name]) : null;
    out.set(c.topic, {advertised, published});
  }
  return out;
}

function validateAll(rec, checksByTopic) {
  const problems = [];
  for (const [topic, s] of rec.stats) {
    const v = checksByTopic.get(topic);
    for (const {message} of s.messages) {
      for (const [which, fn] of [['published', v.published], ['advertised', v.advertised]]) {
        if (fn && !fn(message)) {
          problems.push(`${topic} vs the ${which} schema: ${ajv.errorsText(fn.errors)}`);
          break;
        }
      }
      if (problems.length > 10) return problems;
    }
  }
  return problems;
}

async function api(base, method, url, body) {
  const r = await fetch(`${base}${url}`, {
    method, headers: {'Content-Type': 'application/json'}, body: body ? JSON.stringify(body) : undefined,
  });
  return {status: r.status, body: await r.json().catch(() => null)};
}

async function missionEnds(base, id) {
  const end = Date.now() + missionTimeoutMs;
  while (Date.now() < end) {
    const {body} = await api(base, 'GET', `/api/v1/missions/${id}`);
    if (['succeeded', 'canceled', 'aborted'].includes(body.state)) return body;
    await sleep(250);
  }
  throw new Error(`mission ${id} did not end within ${missionTimeoutMs} ms`);
}

const GREY = (c) => c.r === 0.6 && c.g === 0.6 && c.b === 0.6;
const isJpeg = (b64) => { const b = Buffer.from(b64, 'base64'); return b[0] === 0xff && b[1] === 0xd8 && b.length > 1000; };

function printBandwidth(rec, seconds, label) {
  console.log(`# bytes/s per channel over ${seconds.toFixed(1)} s of ${label} (${serveArgs.join(' ') || 'defaults'}):`);
  console.log('# | topic | schema | messages/s | bytes/s |');
  console.log('# |---|---|---:|---:|');
  let total = 0;
  for (const c of rec.channels) {
    const s = rec.stat(c.topic);
    total += s.bytes;
    console.log(`# | ${c.topic} | ${c.schemaName} | ${(s.count / seconds).toFixed(2)} | ${Math.round(s.bytes / seconds)} |`);
  }
  console.log(`# | all | | | ${Math.round(total / seconds)} |`);
}

async function run() {
  const t0 = Date.now();
  const db = path.join(tmp, 'graph.sqlite');
  seedGraph(cli, paths.world, db, path.join(tmp, 'survey.log'));
  // The graph knows the teddy bear on the bedroom dresser; it now sits on the kitchen counter,
  // so its mission runs the local search and publishes probability maps.
  const world = worldWithObjectMoved(paths.world, tmp, 'teddy bear', {x: 11.2, y: 0.5, z_min: 0.9, z_max: 1.2});
  server = new ServerProcess({cli, world, webRoot: paths.webRoot, db, extraArgs: serveArgs,
                              logFile: path.join(tmp, 'server.log')});
  const port = await server.start();
  const base = `http://127.0.0.1:${port}`;
  const url = `ws://127.0.0.1:${port}/api/v1/foxglove`;
  console.log(`# server on ${base} after ${((Date.now() - t0) / 1000).toFixed(1)} s`);

  const rec = new Recorder(url);
  let schemaChecks = null;
  await checks.run('handshake: subprotocol, serverInfo, advertise with JSON Schemas', async () => {
    await rec.opened();
    checks.expect(rec.ws.protocol === 'foxglove.websocket.v1', `subprotocol "${rec.ws.protocol}"`);
    const info = rec.serverInfo;
    checks.expect(/^vlpg-nav/.test(info.name) && Array.isArray(info.capabilities) &&
                  Array.isArray(info.supportedEncodings) && typeof info.sessionId === 'string' &&
                  info.sessionId.length > 0, `serverInfo ${JSON.stringify(info)}`);
    const topics = rec.channels.map((c) => `${c.topic}:${c.schemaName}`).sort();
    console.log(`# channels: ${topics.join(' ')}`);
    for (const wanted of ['/map:foxglove.Grid', '/probability_map:foxglove.Grid', '/robot/pose:foxglove.PoseInFrame',
      '/robot/trail:foxglove.PosesInFrame', '/tf:foxglove.FrameTransform', '/vlpg/nodes:foxglove.SceneUpdate',
      '/vlpg/viewpoint:foxglove.SceneUpdate', '/camera/image:foxglove.CompressedImage',
      '/camera/annotations:foxglove.ImageAnnotations', '/mission/events:vlpg.MissionEvent', '/mission/log:foxglove.Log']) {
      checks.expect(topics.includes(wanted), `${wanted} is not advertised`);
    }
    for (const c of rec.channels) {
      checks.expect(c.encoding === 'json' && c.schemaEncoding === 'jsonschema', `${c.topic}: ${c.encoding}/${c.schemaEncoding}`);
      const schema = JSON.parse(c.schema);
      checks.expect(schema.title === c.schemaName, `${c.topic}: schema title ${schema.title}`);
      const unparsable = notFoxgloveParsable(schema, c.schemaName);
      checks.expect(!unparsable, `Foxglove could not read the schema of ${c.topic}: ${unparsable}`);
      if (!c.schemaName.startsWith('foxglove.')) continue;
      // Ours must describe the published type: its fields and its required ones.
      const published = publishedSchemas[c.schemaName.slice('foxglove.'.length)];
      checks.expect(published, `@foxglove/schemas has no ${c.schemaName}`);
      checks.expect(!notFoxgloveParsable(published, c.schemaName), `the check rejects the published ${c.schemaName}`);
      const mine = Object.keys(schema.properties).sort().join(',');
      const theirs = Object.keys(published.properties).sort().join(',');
      checks.expect(mine === theirs, `${c.schemaName} fields: advertised ${mine}, published ${theirs}`);
      checks.expect((published.required || []).every((f) => schema.required.includes(f)),
                    `${c.schemaName}: advertised required ${schema.required}, published ${published.required}`);
    }
    schemaChecks = validators(rec.channels);
  });

  await checks.run('every channel subscribed; the map, nodes and pose arrive before any mission', async () => {
    for (const c of rec.channels) rec.subscribe(c);
    await waitFor(() => ['/map', '/vlpg/nodes', '/robot/pose', '/tf'].every((t) => rec.stat(t).count > 0), 10000,
                  'the latched /map and /vlpg/nodes and the live /robot/pose');
    const grid = rec.stat('/map').last.message;
    const cells = Buffer.from(grid.data, 'base64').length;
    checks.expect(grid.fields[0].type === 2 && cells % grid.column_count === 0 && cells > 1000,
                  `/map: ${grid.column_count} columns, ${cells} cells, field ${JSON.stringify(grid.fields)}`);
    const {nodes} = await (await fetch(`${base}/api/v1/graph`)).json();
    const scene = rec.stat('/vlpg/nodes').last.message;
    checks.expect(scene.entities[0].arrows.length === nodes, `/vlpg/nodes: ${scene.entities[0].arrows.length} arrows, graph ${nodes} nodes`);
    console.log(`# one /map message: ${rec.stat('/map').bytes} bytes (${grid.column_count} x ${cells / grid.column_count} cells); ` +
                `one /vlpg/nodes message: ${rec.stat('/vlpg/nodes').bytes} bytes (${nodes} nodes)`);
  });

  let stoveSeconds = 0;
  await checks.run('"view the stove": every channel carries messages valid against @foxglove/schemas', async () => {
    for (const s of rec.stats.values()) Object.assign(s, {count: 0, bytes: 0});
    const started = Date.now();
    const submitted = await api(base, 'POST', '/api/v1/missions', {text: 'view the stove'});
    checks.expect(submitted.status === 202, `POST /api/v1/missions: ${submitted.status}`);
    const mission = await missionEnds(base, submitted.body.id);
    await sleep(600);  // The trail and the nodes are re-sent at most every 0.5 s and 1 s.
    stoveSeconds = (Date.now() - started) / 1000;
    console.log(`# mission ${mission.id} ${mission.state} in ${stoveSeconds.toFixed(1)} s (robot ${mission.result?.duration_s?.toFixed(1)} s)`);
    checks.expect(mission.state === 'succeeded', `the stove mission ended ${mission.state}: ${mission.reason}`);
    const events = rec.stat('/mission/events').messages.map((m) => m.message).filter((e) => e.mission_id === mission.id);
    checks.expect(events.length >= 3 && events.at(-1).type === 'succeeded', `events: ${events.map((e) => e.type)}`);
    checks.expect(events.every((e, i) => i === 0 || e.seq > events[i - 1].seq), 'event seqs do not increase');
    checks.expect(rec.stat('/mission/log').messages.some((m) => /^succeeded: /.test(m.message.message)), 'no log line for the end');
    checks.expect(rec.stat('/camera/image').messages.every((m) => m.message.format === 'jpeg' && isJpeg(m.message.data)),
                  'a /camera/image message is no JPEG');
    checks.expect(rec.stat('/camera/annotations').messages.some((m) => m.message.points.length === 1 &&
                  m.message.points[0].points.length === 4 && /stove/.test(m.message.texts[0].text)),
                  'no /camera/annotations message with the stove box');
    checks.expect(rec.stat('/vlpg/viewpoint').messages.some((m) => m.message.entities[0]?.triangles[0]?.points.length > 3),
                  'no /vlpg/viewpoint message with the FOV fan');
    const scored = rec.stat('/vlpg/nodes').messages.map((m) => m.message.entities[0])
      .find((e) => e.metadata.some((kv) => kv.key === 'query' && kv.value === 'stove'));
    checks.expect(scored && scored.arrows.some((a) => !GREY(a.color)), 'the nodes were not coloured by the stove query');
    const tf = rec.stat('/tf').last.message;
    checks.expect(tf.parent_frame_id === 'map' && tf.child_frame_id === 'base_link', `/tf ${tf.parent_frame_id} -> ${tf.child_frame_id}`);
    checks.expect(rec.stat('/robot/trail').last.message.poses.length > 5, 'the trail is short');
    // /map is sent on subscribing (above) and when the map is replaced, so not during missions.
    const missing = rec.channels.filter((c) => c.topic !== '/probability_map' && rec.stat(c.topic).messages.length === 0);
    checks.expect(missing.length === 0, `no messages on ${missing.map((c) => c.topic)}`);
    const problems = validateAll(rec, schemaChecks);
    checks.expect(problems.length === 0, problems.join('\n'));
  });
  printBandwidth(rec, stoveSeconds, 'the "view the stove" mission');

  await checks.run('"view the teddy bear" (moved): /probability_map grids valid against foxglove.Grid', async () => {
    for (const s of rec.stats.values()) Object.assign(s, {count: 0, bytes: 0, messages: []});
    const started = Date.now();
    const submitted = await api(base, 'POST', '/api/v1/missions', {text: 'view the teddy bear'});
    checks.expect(submitted.status === 202, `POST /api/v1/missions: ${submitted.status}`);
    await waitFor(() => rec.stat('/probability_map').count > 0, missionTimeoutMs, 'a /probability_map message');
    await sleep(5000);  // Some more local-search updates for the bandwidth table.
    printBandwidth(rec, (Date.now() - started) / 1000, 'the "view the teddy bear" mission up to its local search');
    await api(base, 'POST', `/api/v1/missions/${submitted.body.id}/cancel`);
    await missionEnds(base, submitted.body.id);
    const grid = rec.stat('/probability_map').last.message;
    const cells = Buffer.from(grid.data, 'base64');
    checks.expect(grid.fields[0].name === 'p_l' && grid.fields[0].type === 1 && cells.length % grid.column_count === 0 &&
                  cells.some((v) => v > 0), `/probability_map: ${grid.column_count} columns, ${cells.length} cells`);
    const problems = validateAll(rec, schemaChecks);
    checks.expect(problems.length === 0, problems.join('\n'));
  });

  await checks.run('unsubscribing stops the flow; subscribing again restarts it', async () => {
    for (const [id] of rec.bySubscription) rec.client.unsubscribe(id);
    await sleep(500);  // Frames already written may still arrive.
    const before = rec.total();
    await sleep(1500);
    checks.expect(rec.total() === before, `${rec.total() - before} messages after unsubscribing`);
    const pose = rec.stat('/robot/pose');
    const n = pose.count;
    rec.subscribe(channelOf(rec, '/robot/pose'));
    await waitFor(() => pose.count > n + 3, 5000, '/robot/pose after subscribing again');
  });

  await checks.run('malformed client messages get status errors; connection and service survive', async () => {
    const before = rec.statuses.length;
    rec.ws.send('this is not JSON');
    rec.ws.send(JSON.stringify({op: 'subscribe'}));
    rec.ws.send(JSON.stringify({op: 'subscribe', subscriptions: [{id: 99, channelId: 12345}]}));
    rec.ws.send(JSON.stringify({op: 'unsubscribe', subscriptionIds: [424242]}));
    rec.ws.send(JSON.stringify({op: 'frobnicate'}));
    rec.ws.send(JSON.stringify([1, 2, 3]));
    rec.ws.send(Buffer.from([0x07, 1, 2]));
    rec.ws.send(Buffer.from([0x01, 1, 0, 0, 0, 0x7b, 0x7d]));  // clientPublish is not offered.
    await waitFor(() => rec.statuses.length >= before + 8, 5000, '8 status messages');
    const got = rec.statuses.slice(before);
    checks.expect(got.every((s) => s.op === 'status' && s.level === 2 && s.message.length > 0),
                  `statuses ${JSON.stringify(got)}`);
    console.log(`# e.g. ${got.slice(0, 3).map((s) => JSON.stringify(s.message)).join(', ')}`);
    const n = rec.stat('/robot/pose').count;
    await waitFor(() => rec.stat('/robot/pose').count > n + 3, 5000, '/robot/pose after the malformed messages');
    checks.expect(rec.closed === null, `closed ${JSON.stringify(rec.closed)}`);
    checks.expect((await fetch(`${base}/healthz`)).ok, '/healthz');
    checks.expect(rec.errors.length === 0, `client errors: ${rec.errors.map(String)}`);
  });

  await checks.run('an upgrade without the foxglove.websocket.v1 subprotocol is refused with 400', async () => {
    const status = await new Promise((resolve) => {
      const ws = new WebSocket(url);
      ws.on('unexpected-response', (req, res) => { resolve(res.statusCode); ws.terminate(); });
      ws.on('open', () => { resolve('opened'); ws.close(); });
      ws.on('error', () => {});
    });
    checks.expect(status === 400, `status ${status}`);
  });

  await checks.run('SIGTERM closes the Foxglove client with 1001 and the service exits 0', async () => {
    const exit = await server.stop();
    server = null;
    await waitFor(() => rec.closed !== null, 5000, 'the close');
    checks.expect(rec.closed.code === 1001, `closed ${JSON.stringify(rec.closed)}`);
    checks.expect(exit.code === 0, `exit ${JSON.stringify(exit)}`);
  });
}

run()
  .catch((e) => checks.fail('test harness', e))
  .finally(async () => {
    clearTimeout(watchdog);
    await cleanup();
    console.log(`# ${checks.passed} passed, ${checks.failed} failed`);
    process.exit(checks.failed === 0 ? 0 : 1);
  });
