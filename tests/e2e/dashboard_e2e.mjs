// Browser test of the web dashboard: the real `vlpg-nav serve` with the simulated robot on a
// loopback port, driven through Debian's chromium by playwright-core (never a downloaded
// browser). Usage: node dashboard_e2e.mjs [path/to/vlpg-nav]
//
// Environment: VLPG_CLI_PATH (the binary, or argv[2]), VLPG_SOURCE_DIR (the repository; default
// ../.. of this file), VLPG_CHROMIUM (default /usr/bin/chromium), VLPG_E2E_NODE_MODULES (where
// `npm ci` put playwright-core; default ./node_modules), VLPG_E2E_ARTIFACTS (screenshots and
// logs; default $TMPDIR/vlpg-e2e-artifacts), VLPG_E2E_SERVE_ARGS (extra serve flags, space separated),
// default --sim-rate 5), VLPG_E2E_SCREENSHOT (when set: serve explores the house itself on its first start
// and the finished-mission screenshot is also written to this path, e.g. web/screenshot.png for the
// README), VLPG_E2E_MISSION_TIMEOUT_S (default 240).

import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

import {Checks, browserHarness, canvasStats} from './checks.mjs';
import {ServerProcess, defaultPaths, seedGraph, worldWithObjectMoved} from './server.mjs';

const paths = defaultPaths();
const {cli, chromium, artifacts, flags: BROWSER_FLAGS} = browserHarness('dashboard_e2e.mjs');
const missionTimeoutMs = Number(process.env.VLPG_E2E_MISSION_TIMEOUT_S || 240) * 1000;
// The simulated robot at 5x real time: a mission takes seconds, the pacing stays real.
const serveArgs = (process.env.VLPG_E2E_SERVE_ARGS ?? '--sim-rate 5').split(' ').filter(Boolean);

const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'vlpg-e2e-'));
const checks = new Checks();
let server = null;
let context = null;
const watchdog = setTimeout(() => {
  console.error('dashboard_e2e: overall timeout; stopping');
  cleanup().finally(() => process.exit(1));
}, 560000);

async function cleanup() {
  if (context) await context.close().catch(() => {});
  if (server) await server.stop().catch(() => {});
  fs.rmSync(tmp, {recursive: true, force: true});
}

async function shot(page, name) {
  const file = path.join(artifacts, name);
  await page.screenshot({path: file});
  return file;
}

const stateOf = (page) => page.locator('#mission-state').textContent();

async function waitForState(page, states, timeoutMs) {
  await page.waitForFunction((wanted) => wanted.includes(document.querySelector('#mission-state').textContent),
                             states, {timeout: timeoutMs, polling: 200});
  return stateOf(page);
}

async function startMission(page, text) {
  await page.fill('#query', text);
  await page.click('#start');
}

async function run() {
  const db = path.join(tmp, 'graph.sqlite');
  const t0 = Date.now();
  // The README's screenshot shows the graph `serve` explores on its first start; the checks
  // (the moved teddy bear among them) use a lattice survey of the whole house.
  if (!process.env.VLPG_E2E_SCREENSHOT) seedGraph(cli, paths.world, db, path.join(artifacts, 'survey.log'));
  // The graph knows the teddy bear on the bedroom dresser; it now sits on the kitchen counter.
  const world = worldWithObjectMoved(paths.world, tmp, 'teddy bear', {x: 11.2, y: 0.5, z_min: 0.9, z_max: 1.2});
  server = new ServerProcess({cli, world, webRoot: paths.webRoot, db, extraArgs: serveArgs,
                              logFile: path.join(artifacts, 'server.log')});
  const port = await server.start();
  const base = `http://127.0.0.1:${port}`;
  console.log(`# server on ${base} after ${((Date.now() - t0) / 1000).toFixed(1)} s`);

  context = await chromium.launchPersistentContext(path.join(tmp, 'profile'), {
    executablePath: process.env.VLPG_CHROMIUM || '/usr/bin/chromium',
    headless: true, args: BROWSER_FLAGS, viewport: {width: 1280, height: 860},
  });
  const page = context.pages()[0] || await context.newPage();
  const consoleErrors = [];
  let expect422 = false;
  page.on('console', (m) => {
    if (m.type() !== 'error') return;
    const url = m.location().url || '';
    // The one error the page cannot avoid: Chromium logs the refused "hello there" POST.
    if (expect422 && /status of 422/.test(m.text()) && url.endsWith('/api/v1/missions')) return;
    consoleErrors.push(`${m.text()} (${url})`);
  });
  // The stream runs through a proxy that can lose one event and drop the connection, as a
  // network would: the page must reconnect and fetch what it missed by seq.
  const wsControl = {dropAndClose: false, dropped: [], connections: 0, holdPose: false};
  await page.routeWebSocket(/\/api\/v1\/stream$/, (ws) => {
    wsControl.connections += 1;
    const server = ws.connectToServer();
    server.onMessage((m) => {
      if (wsControl.holdPose && typeof m === 'string' && JSON.parse(m).topic === 'pose') return;
      if (wsControl.dropAndClose && typeof m === 'string' && JSON.parse(m).topic === 'events') {
        wsControl.dropAndClose = false;
        wsControl.dropped.push(JSON.parse(m).seq);
        ws.close({code: 4000, reason: 'e2e: connection lost'});
        server.close();
        return;
      }
      ws.send(m);
    });
  });
  page.on('pageerror', (e) => consoleErrors.push(`uncaught: ${e.message}`));
  page.on('requestfailed', (r) => consoleErrors.push(`request failed: ${r.url()} ${r.failure()?.errorText}`));

  await checks.run('page loads, stream connects', async () => {
    await page.goto(base, {waitUntil: 'load'});
    await page.waitForSelector('body[data-ready="true"]', {timeout: 20000});
    await page.waitForSelector('#connection[data-state="open"]', {timeout: 10000});
    await page.waitForSelector('#stale[data-state="live"]', {timeout: 10000});
    await page.waitForSelector('#robot[data-state="live"]', {timeout: 10000});
    const robot = await page.textContent('#robot');
    checks.expect(robot === 'robot: simulated', `robot badge says '${robot}'`);
  });
  await checks.run('map canvas shows the occupancy map', async () => {
    const s = await canvasStats(page, '#map');
    checks.expect(s.width > 300 && s.height > 200, `map canvas is ${s.width}x${s.height}`);
    checks.expect(s.opaqueShare > 0.2 && s.colours >= 3, `map canvas looks empty: ${JSON.stringify(s)}`);
  });
  await checks.run('VLPG nodes drawn (all of GET /api/v1/graph)', async () => {
    const graph = await (await fetch(`${base}/api/v1/graph`)).json();
    checks.expect(graph.nodes > 100, `graph has ${graph.nodes} nodes`);
    await page.waitForFunction((n) => document.querySelector('#map').dataset.nodes === String(n), graph.nodes,
                               {timeout: 10000});
  });
  await checks.run('object and room labels, a scale bar, the node key; no heatmap key without a heatmap', async () => {
    const graph = await (await fetch(`${base}/api/v1/graph`)).json();
    checks.expect(graph.objects.length > 20 && graph.rooms.length >= 5,
                  `GET /api/v1/graph: ${graph.objects.length} objects, ${graph.rooms.length} rooms`);
    checks.expect(graph.camera.hfov_deg === 90 && graph.camera.range_m === 4, `camera ${JSON.stringify(graph.camera)}`);
    await page.waitForFunction((n) => document.querySelector('#map').dataset.labels === String(n),
                               graph.objects.length + graph.rooms.length, {timeout: 5000});
    checks.expect(Number(await page.getAttribute('#map', 'data-scale-bar')) > 0, 'no scale bar');
    checks.expect(await page.isVisible('#node-key'), 'no key for the node colours');
    checks.expect(!(await page.isVisible('#heat-key')), 'heatmap key shown without a heatmap');
  });
  await checks.run('the objects to ask for are listed by the query box and fill it', async () => {
    await page.click('#askable summary');
    const names = await page.$$eval('#askable-list button', (b) => b.map((x) => x.textContent));
    checks.expect(names.includes('stove') && names.includes('sofa') && names.length > 15, `askable: ${names}`);
    await page.click('#askable-list button:text-is("stove")');
    checks.expect((await page.inputValue('#query')) === 'view the stove', `query reads ${await page.inputValue('#query')}`);
    checks.expect(await page.$$eval('#askable-objects option', (o) => o.length) === names.length, 'datalist');
    await page.click('#askable summary');
    await page.fill('#query', '');
  });
  await checks.run('keyboard: arrows pan, + zooms, 0 fits, Enter opens the node popup, Escape closes it', async () => {
    const view = async () => {
      await page.waitForTimeout(120);
      return (await page.getAttribute('#map', 'data-view')).split(',').map(Number);
    };
    await page.focus('#map');
    const v0 = await view();
    await page.keyboard.press('ArrowLeft');
    const v1 = await view();
    checks.expect(v1[0] < v0[0] && v1[1] === v0[1], `ArrowLeft: ${v0} -> ${v1}`);
    await page.keyboard.press('+');
    const v2 = await view();
    checks.expect(v2[2] > v1[2], `+: scale ${v1[2]} -> ${v2[2]}`);
    await page.keyboard.press('0');
    const v3 = await view();
    checks.expect(v3.every((v, i) => Math.abs(v - v0[i]) < 1e-9), `0: ${v0} vs ${v3}`);
    await page.keyboard.press('Enter');
    await page.waitForSelector('#node-popup:not([hidden])', {timeout: 3000});
    checks.expect(/node \d+/.test(await page.textContent('#node-popup')), 'popup text');
    await page.keyboard.press('Escape');
    await page.waitForSelector('#node-popup[hidden]', {state: 'attached', timeout: 3000});
  });
  await checks.run('wheel zooms, drag pans, "fit" restores the map view', async () => {
    const box = await page.locator('#map').boundingBox();
    const view = async () => {
      await page.waitForTimeout(150);
      return (await page.getAttribute('#map', 'data-view')).split(',').map(Number);
    };
    const v0 = await view();
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.wheel(0, -400);
    const v1 = await view();
    checks.expect(v1[2] > 1.3 * v0[2], `zoom: scale ${v0[2]} -> ${v1[2]}`);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + 120, box.y + box.height / 2 + 60, {steps: 6});
    await page.mouse.up();
    const v2 = await view();
    checks.expect(Math.abs(v1[0] - v2[0] - 120 / v1[2]) < 1e-6 && Math.abs(v2[1] - v1[1] - 60 / v1[2]) < 1e-6,
                  `pan: centre ${v1.slice(0, 2)} -> ${v2.slice(0, 2)}`);
    await page.click('#fit-map');
    const v3 = await view();
    checks.expect(v3.every((v, i) => Math.abs(v - v0[i]) < 1e-9), `fit: ${v0} vs ${v3}`);
  });
  await checks.run('robot pose drawn from the stream', async () => {
    await page.waitForSelector('#map[data-pose="1"]', {timeout: 10000});
  });
  await shot(page, '01-loaded.png');

  let succeededShot = null;
  let detectedCaption = '';
  await checks.run('"view the stove" reaches succeeded', async () => {
    await startMission(page, 'view the stove');
    await page.waitForFunction(() => document.querySelector('#mission-title').textContent.includes('stove'),
                               null, {timeout: 10000});
    wsControl.dropAndClose = true;  // The next event is lost with the connection.
    await page.waitForSelector('#map[data-scored]:not([data-scored="0"])', {timeout: 15000});
    await page.waitForSelector('#map:not([data-clusters="0"])', {timeout: 15000});
    await page.waitForFunction(() => Number(document.querySelector('#camera').dataset.frames || 0) > 0,
                               null, {timeout: 60000});
    await page.waitForFunction(() => Number(document.querySelector('#camera').dataset.detections || 0) > 0,
                               null, {timeout: missionTimeoutMs});
    detectedCaption = await page.textContent('#camera-info');
    const state = await waitForState(page, ['succeeded', 'aborted', 'canceled'], missionTimeoutMs);
    checks.expect(state === 'succeeded', `mission ended ${state}: ${await page.textContent('#mission-reason')}`);
    await page.waitForSelector('#mission-result:not([hidden]) .r-angular-error', {timeout: 10000});
    const types = await page.$$eval('#timeline li', (lis) => lis.map((li) => li.dataset.type));
    checks.expect(types.includes('accepted') && types.includes('succeeded'), `timeline: ${types.join(',')}`);
    const err = await page.textContent('#mission-result .r-angular-error');
    checks.expect(/^\d+(\.\d)?°$/.test(err), `angular error cell reads "${err}"`);
    const answer = await page.textContent('#mission-result .r-answer');
    checks.expect(answer === 'the stove is in view', `answer reads "${answer}"`);
    // The camera keeps the frame the mission ended on (boxed by the service), not "no mission".
    await page.waitForSelector('#camera[data-held]', {timeout: 10000});
    await page.waitForTimeout(1000);  // Frames keep streaming without a mission.
    const caption = await page.textContent('#camera-info');
    checks.expect(/ended: the stove is in view/.test(caption), `camera caption after the end: "${caption}"`);
    checks.expect((await page.$$eval('#timeline li[data-pending]', (l) => l.length)) === 0,
                  '"detected" still waits for a frame after the end');
    succeededShot = await shot(page, '02-succeeded.png');
  });
  await checks.run('stream reconnects and resyncs the lost event by seq', async () => {
    checks.expect(wsControl.dropped.length === 1, `dropped events: ${wsControl.dropped}`);
    checks.expect(wsControl.connections >= 2, `stream connections: ${wsControl.connections}`);
    await page.waitForSelector('#connection[data-state="open"]', {timeout: 10000});
    await page.waitForSelector(`#timeline li[data-seq="${wsControl.dropped[0]}"]`, {timeout: 10000});
    const id = Number((await page.textContent('#mission-title')).match(/#(\d+)/)[1]);
    const {events} = await (await fetch(`${base}/api/v1/missions/${id}/events`)).json();
    const shown = await page.$$eval('#timeline li', (lis) => lis.map((li) => Number(li.dataset.seq)));
    checks.expect(JSON.stringify(shown) === JSON.stringify(events.map((e) => e.seq)),
                  `timeline seqs ${shown} != stored ${events.map((e) => e.seq)}`);
  });
  await checks.run('stale-data badge when the poses stop, live again when they resume', async () => {
    wsControl.holdPose = true;
    await page.waitForSelector('#stale[data-state="stale"]', {timeout: 5000});
    wsControl.holdPose = false;
    await page.waitForSelector('#stale[data-state="live"]', {timeout: 5000});
  });
  await checks.run('camera panel shows frames with the detection', async () => {
    const s = await canvasStats(page, '#camera');
    checks.expect(s.opaqueShare > 0.9 && s.colours >= 4, `camera canvas looks empty: ${JSON.stringify(s)}`);
    checks.expect(Number(await page.getAttribute('#camera', 'data-detections')) > 0,
                  'no frame with a detection box was shown during the mission');
    checks.expect(/stove detected \(score [01]\.\d\d\), horizontal error \d+ px/.test(detectedCaption), `caption: "${detectedCaption}"`);
  });
  await checks.run('no heatmap for a mission without local search', async () => {
    const id = Number((await page.textContent('#mission-title')).match(/#(\d+)/)[1]);
    const pm = await fetch(`${base}/api/v1/missions/${id}/probability_map`);
    const heat = await page.getAttribute('#map', 'data-heat');
    const replans = await page.$$eval('#timeline li[data-type="replan"]', (l) => l.length);
    checks.expect(pm.status === 404 ? heat === '0' && replans === 0 : pm.ok && heat === '1',
                  `probability_map ${pm.status}, overlay drawn ${heat}, replans ${replans}`);
  });
  if (succeededShot && process.env.VLPG_E2E_SCREENSHOT) fs.copyFileSync(succeededShot, process.env.VLPG_E2E_SCREENSHOT);

  await checks.run('node popup on click', async () => {
    const ranked = await (await fetch(`${base}/api/v1/viewpoints`, {
      method: 'POST', headers: {'Content-Type': 'application/json'}, body: JSON.stringify({object: 'stove'}),
    })).json();
    const {x, y} = ranked.clusters[0].best_node.pose;
    const box = await page.locator('#map').boundingBox();
    const [cx, cy, scale] = (await page.getAttribute('#map', 'data-view')).split(',').map(Number);
    await page.mouse.click(box.x + box.width / 2 + (x - cx) * scale, box.y + box.height / 2 - (y - cy) * scale);
    await page.waitForSelector('#node-popup:not([hidden])', {timeout: 3000});
    const text = await page.textContent('#node-popup');
    checks.expect(/node \d+/.test(text) && /heading -?\d+°/.test(text), `popup: "${text}"`);
    const score = text.match(/p\(stove\) ([01]\.\d{3})/);
    checks.expect(score && Number(score[1]) >= ranked.clusters[0].best_node.probability - 1e-3,
                  `popup of the best viewpoint's spot (p ${ranked.clusters[0].best_node.probability}): "${text}"`);
  });

  await checks.run('"view the teddy bear" (moved since the graph was built): live heatmap', async () => {
    await startMission(page, 'view the teddy bear');
    await page.waitForFunction(() => document.querySelector('#mission-title').textContent.includes('teddy bear'),
                               null, {timeout: 10000});
    await page.waitForSelector('#map[data-heat="1"]', {timeout: missionTimeoutMs});
    const state = await stateOf(page);
    checks.expect(state === 'executing', `heatmap only after the mission ended (${state})`);
    checks.expect(await page.isVisible('#heat-key'), 'no heatmap key with the heatmap');
    await page.waitForSelector('#timeline li[data-type="replan"]', {timeout: 5000});
    const legend = await canvasStats(page, '#heat-legend');
    checks.expect(legend.colours >= 4, `legend: ${JSON.stringify(legend)}`);
    const at = async (v) => {
      await page.fill('#heat-opacity', String(v));
      await page.waitForTimeout(150);
      return canvasStats(page, '#map');
    };
    const off = await at(0);
    const on = await at(100);
    checks.expect(on.hash !== off.hash, 'the opacity slider does not change the map');
    await page.fill('#heat-opacity', '60');
    await shot(page, '03-local-search.png');
  });

  await checks.run('the second mission is canceled with the button', async () => {
    await page.waitForSelector('#cancel:not([disabled])', {timeout: 5000});
    await page.click('#cancel');
    const state = await waitForState(page, ['canceled', 'succeeded', 'aborted'], 60000);
    checks.expect(state === 'canceled', `mission ended ${state}`);
    await page.waitForSelector('#past-missions li[data-state="canceled"]', {timeout: 10000});
    await page.waitForSelector('#past-missions li[data-state="succeeded"]', {timeout: 10000});
    await shot(page, '04-canceled.png');
  });

  await checks.run('a query with no object shows the error', async () => {
    expect422 = true;
    await startMission(page, 'hello there');
    await page.waitForSelector('#query-error:not([hidden])', {timeout: 10000});
    const text = await page.textContent('#query-error');
    checks.expect(/no object/i.test(text), `error reads "${text}"`);
    expect422 = false;
    await shot(page, '05-no-object.png');
  });

  await checks.run('a past mission opens from the list with its result and timeline', async () => {
    await page.click('#past-missions li[data-state="succeeded"] button');
    await page.waitForFunction(() => document.querySelector('#mission-title').textContent.includes('stove'),
                               null, {timeout: 5000});
    checks.expect((await stateOf(page)) === 'succeeded', `state ${await stateOf(page)}`);
    await page.waitForSelector('#mission-result:not([hidden]) .r-SAE', {timeout: 5000});
    await page.waitForSelector('#timeline li[data-type="succeeded"]', {timeout: 5000});
    checks.expect((await page.getAttribute('#map', 'data-heat')) === '0', 'heatmap of the other mission still drawn');
  });
  await checks.run('Explore asks first, starts an exploration, shows its progress live; cancel ends it', async () => {
    let asked = '';
    page.once('dialog', (d) => {
      asked = d.message();
      d.accept();
    });
    await page.click('#explore');
    await page.waitForSelector('#exploration:not([hidden])', {timeout: 10000});
    checks.expect(/Explore the house/.test(asked), `confirmation asked '${asked}'`);
    const {explorations} = await (await fetch(`${base}/api/v1/explorations?limit=1`)).json();
    checks.expect(explorations.length === 1, `GET /api/v1/explorations lists ${explorations.length}`);
    // Progress arrives on the stream (robot time grows) while it runs.
    await page.waitForFunction(() => Number(document.querySelector('#exploration-progress').dataset.robotTime) > 1,
                               null, {timeout: 30000, polling: 200});
    const text = await page.textContent('#exploration-progress');
    checks.expect(/nodes added .* m² explored/.test(text), `progress reads '${text}'`);
    await page.click('#exploration-cancel');
    await page.waitForFunction(() => document.querySelector('#exploration-state').textContent === 'canceled',
                               null, {timeout: 15000, polling: 200});
    const reason = await page.textContent('#exploration-reason');
    checks.expect(/canceled/.test(reason), `end reason reads '${reason}'`);
    await shot(page, 'exploration.png');
  });
  await checks.run('phone-sized layout', async () => {
    await page.setViewportSize({width: 390, height: 844});
    await page.waitForTimeout(300);
    const m = await page.evaluate(() => ({scroll: document.documentElement.scrollWidth,
                                          map: document.querySelector('#map').clientWidth}));
    checks.expect(m.scroll <= 392, `page scrolls sideways: ${m.scroll} px wide`);
    checks.expect(m.map >= 340, `map is ${m.map} px wide`);
    const s = await canvasStats(page, '#map');
    checks.expect(s.opaqueShare > 0.2, 'map empty after the resize');
    // The mission's state and the camera are above the fold, the map below them.
    const top = (sel) => page.evaluate((q) => document.querySelector(q).getBoundingClientRect().top, sel);
    await page.evaluate(() => window.scrollTo(0, 0));
    const [stateTop, cameraTop] = [await top('#mission-state'), await top('#camera')];
    checks.expect(stateTop < 844 && cameraTop < 844, `below the fold: state at ${stateTop}, camera at ${cameraTop}`);
    await shot(page, '06-phone.png');
  });

  await checks.run('no console errors', async () => {
    checks.expect(consoleErrors.length === 0, consoleErrors.join('\n'));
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
console.log(`# ${checks.passed} passed, ${checks.failed} failed in ${((Date.now() - started) / 1000).toFixed(1)} s;` +
            ` artifacts in ${artifacts}`);
process.exit(checks.failed === 0 && checks.passed > 0 ? 0 : 1);
