// Browser test of the origin rules (docs/service.md, "What the defaults protect against"): a page served
// from another origin in Debian's chromium (playwright-core, never a downloaded browser) tries
// what any web page the user opens could try against the service on loopback: a simple
// cross-site POST that starts a mission, a preflighted JSON POST, WebSockets to the dashboard
// stream and the Foxglove endpoint, and DNS rebinding (a foreign name resolved to 127.0.0.1).
// All must be refused while the dashboard itself, on the service's own origin, keeps working.
// Usage: node cross_origin_e2e.mjs [path/to/vlpg-nav]; environment as dashboard_e2e.mjs.

import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';

import {Checks, browserHarness} from './checks.mjs';
import {ServerProcess, defaultPaths, seedGraph} from './server.mjs';

const paths = defaultPaths();
// evil.example resolves to this machine, as a rebinding attacker's name would.
const {cli, chromium, artifacts, flags} =
    browserHarness('cross_origin_e2e.mjs', ['--host-resolver-rules=MAP evil.example 127.0.0.1']);
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'vlpg-xorigin-'));
const checks = new Checks();
let server = null;
let context = null;
let evil = null;
const watchdog = setTimeout(() => {
  console.error('cross_origin_e2e: overall timeout; stopping');
  cleanup().finally(() => process.exit(1));
}, 240000);

async function cleanup() {
  if (context) await context.close().catch(() => {});
  if (evil) evil.close();
  if (server) await server.stop().catch(() => {});
  fs.rmSync(tmp, {recursive: true, force: true});
}

// What the hostile page runs against 'target' (the service's base URL): each attempt's outcome.
function attackScript(target) {
  return `
    const target = ${JSON.stringify(target)};
    const ws = (url, protocols) => new Promise((resolve) => {
      const s = new WebSocket(url, protocols);
      s.onopen = () => { resolve('open'); s.close(); };
      s.onerror = () => resolve('error');
    });
    window.results = (async () => {
      const out = {};
      // A "simple" request: no preflight, the response is opaque but the request is sent.
      out.simplePost = await fetch(target + '/api/v1/missions', {method: 'POST', mode: 'no-cors',
          headers: {'Content-Type': 'text/plain'}, body: '{"text": "view the stove"}'})
        .then((r) => r.type, (e) => 'failed: ' + e.message);
      out.jsonPost = await fetch(target + '/api/v1/missions', {method: 'POST',
          headers: {'Content-Type': 'application/json'}, body: '{"text": "view the stove"}'})
        .then((r) => 'status ' + r.status, (e) => 'failed: ' + e.message);
      out.stream = await ws(target.replace('http', 'ws') + '/api/v1/stream');
      out.foxglove = await ws(target.replace('http', 'ws') + '/api/v1/foxglove', ['foxglove.websocket.v1']);
      return out;
    })();`;
}

async function run() {
  const db = path.join(tmp, 'graph.sqlite');
  seedGraph(cli, paths.world, db, path.join(artifacts, 'xorigin-survey.log'));
  server = new ServerProcess({cli, world: paths.world, webRoot: paths.webRoot, db,
                              extraArgs: ['--sim-rate', '5'],
                              logFile: path.join(artifacts, 'xorigin-server.log')});
  const port = await server.start();
  const base = `http://127.0.0.1:${port}`;
  // The hostile site: another port is another origin; evil.example is another site as well.
  evil = http.createServer((req, res) => {
    res.writeHead(200, {'Content-Type': 'text/html; charset=utf-8'});
    res.end(`<!doctype html><title>evil</title><script>${attackScript(base)}</script>`);
  });
  await new Promise((resolve) => evil.listen(0, '127.0.0.1', resolve));
  const evilPort = evil.address().port;
  const missions = async () => (await (await fetch(`${base}/api/v1/missions`)).json()).missions.length;

  context = await chromium.launchPersistentContext(path.join(tmp, 'profile'), {
    executablePath: process.env.VLPG_CHROMIUM || '/usr/bin/chromium', headless: true, args: flags,
  });
  const page = context.pages()[0] || await context.newPage();

  for (const site of [`http://127.0.0.1:${evilPort}`, `http://evil.example:${evilPort}`]) {
    await checks.run(`a page from ${site} can neither start a mission nor open the WebSockets`, async () => {
      await page.goto(`${site}/`, {waitUntil: 'load'});
      const r = await page.evaluate(() => window.results);
      checks.expect(r.simplePost === 'opaque' || r.simplePost.startsWith('failed'), `simple POST: ${r.simplePost}`);
      checks.expect(r.jsonPost.startsWith('failed'), `preflighted POST was answered: ${r.jsonPost}`);
      checks.expect(r.stream === 'error', `stream WebSocket: ${r.stream}`);
      checks.expect(r.foxglove === 'error', `Foxglove WebSocket: ${r.foxglove}`);
      checks.expect(await missions() === 0, 'a mission was created');
    });
  }
  await checks.run('the simple POST reached the service and was refused with 403', async () => {
    const metrics = await (await fetch(`${base}/metrics`)).text();
    const refused = metrics.match(/vlpg_http_requests_total\{route="refused",method="POST",status="403"\} (\d+)/);
    checks.expect(refused && Number(refused[1]) >= 2, `no refused POSTs counted:\n${metrics.split('\n').filter((l) => l.includes('refused')).join('\n')}`);
  });
  await checks.run('DNS rebinding: the service refuses a page under a foreign name', async () => {
    const response = await page.goto(`http://evil.example:${port}/`, {waitUntil: 'load'});
    checks.expect(response.status() === 403, `GET / by evil.example answered ${response.status()}`);
    const body = await response.json();
    checks.expect(body.error.code === 'forbidden_host', `code ${body.error.code}`);
  });
  await checks.run('the dashboard on its own origin still works: stream, POST and WebSocket', async () => {
    await page.goto(base, {waitUntil: 'load'});
    await page.waitForSelector('body[data-ready="true"]', {timeout: 20000});
    await page.waitForSelector('#connection[data-state="open"]', {timeout: 10000});
    const r = await page.evaluate(async () => {
      const post = await fetch('/api/v1/viewpoints', {method: 'POST', headers: {'Content-Type': 'application/json'},
                                                      body: JSON.stringify({object: 'stove'})});
      const opened = await new Promise((resolve) => {
        const s = new WebSocket(`ws://${location.host}/api/v1/foxglove`, ['foxglove.websocket.v1']);
        s.onopen = () => { resolve('open'); s.close(); };
        s.onerror = () => resolve('error');
      });
      return {post: post.status, foxglove: opened};
    });
    checks.expect(r.post === 200, `same-origin POST answered ${r.post}`);
    checks.expect(r.foxglove === 'open', `same-origin Foxglove WebSocket: ${r.foxglove}`);
  });
  await checks.run('tools without an Origin (node fetch) still POST', async () => {
    const r = await fetch(`${base}/api/v1/viewpoints`, {method: 'POST', headers: {'Content-Type': 'application/json'},
                                                        body: JSON.stringify({object: 'stove'})});
    checks.expect(r.status === 200, `POST answered ${r.status}`);
  });
}

const started = Date.now();
try {
  await run();
} catch (e) {
  checks.fail('setup', e);
}
await cleanup();
clearTimeout(watchdog);
console.log(`# ${checks.passed} passed, ${checks.failed} failed in ${((Date.now() - started) / 1000).toFixed(1)} s`);
process.exit(checks.failed === 0 && checks.passed > 0 ? 0 : 1);
