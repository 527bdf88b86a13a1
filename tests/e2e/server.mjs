// Starts the real `vlpg-nav serve` on a free loopback port (--port 0) and reads the chosen
// port from its JSON "listening" log line on stderr, as tests/api/server_process.h does.

import {spawn, spawnSync} from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import readline from 'node:readline';

// A graph of the default world without waiting for exploration: the lattice survey the API
// tests seed from (~1000 nodes in a few seconds).
export function seedGraph(cli, world, db, logFile) {
  const r = spawnSync(cli, ['survey', '--world', world, '--db', db, '--spacing', '0.7'],
                      {encoding: 'utf8', timeout: 120000});
  fs.writeFileSync(logFile, `${r.stdout || ''}${r.stderr || ''}`);
  if (r.status !== 0) throw new Error(`vlpg-nav survey failed (${r.status ?? r.signal}); see ${logFile}`);
}

export class ServerProcess {
  constructor({cli, world, webRoot, db, extraArgs = [], logFile}) {
    this.args = ['serve', '--port', '0', '--db', db, '--world', world, '--web-root', webRoot, ...extraArgs];
    this.cli = cli;
    this.log = fs.createWriteStream(logFile);
    this.lines = [];
    this.child = null;
  }

  // Resolves with the port once the server logs "listening"; rejects when it exits first.
  start(timeoutMs = 120000) {
    this.child = spawn(this.cli, this.args, {stdio: ['ignore', 'ignore', 'pipe']});
    return new Promise((resolve, reject) => {
      const timer = setTimeout(() => reject(new Error(`no "listening" log line within ${timeoutMs} ms`)),
                               timeoutMs);
      readline.createInterface({input: this.child.stderr}).on('line', (line) => {
        this.log.write(`${line}\n`);
        this.lines.push(line);
        let j = null;
        try {
          j = JSON.parse(line);
        } catch {
          return;
        }
        if (j && j.msg === 'listening' && j.port) {
          clearTimeout(timer);
          this.port = j.port;
          resolve(j.port);
        }
      });
      this.child.on('exit', (code, signal) => {
        clearTimeout(timer);
        this.exit = {code, signal};
        reject(new Error(`vlpg-nav serve exited (${code ?? signal}) before listening:\n` +
                         this.lines.slice(-20).join('\n')));
      });
    });
  }

  // SIGTERM, then SIGKILL after 'graceMs'; resolves with the exit code or signal.
  async stop(graceMs = 10000) {
    const child = this.child;
    if (!child || this.exit) return this.exit;
    const exited = new Promise((resolve) => child.once('exit', (code, signal) => resolve({code, signal})));
    child.kill('SIGTERM');
    const timer = setTimeout(() => child.kill('SIGKILL'), graceMs);
    const result = await exited;
    clearTimeout(timer);
    this.log.end();
    return result;
  }
}

export function defaultPaths() {
  const here = path.dirname(new URL(import.meta.url).pathname);
  const source = process.env.VLPG_SOURCE_DIR || path.resolve(here, '..', '..');
  return {
    source,
    world: path.join(source, 'server', 'worlds', 'two_bedroom_house'),
    webRoot: path.join(source, 'web'),
  };
}

// A copy of the world folder 'world' under 'dir' (same folder name, so the same site and
// graph) where the one object of 'category' was moved to 'to' = {x, y, z_min, z_max}: the
// paper's displaced-object case. The VLPG still holds views of the old place, so a mission
// for it finds nothing there and runs the local search on the probability map.
export function worldWithObjectMoved(world, dir, category, to) {
  const copy = path.join(dir, path.basename(world));
  fs.cpSync(world, copy, {recursive: true});
  const file = path.join(copy, 'objects.json');
  const doc = JSON.parse(fs.readFileSync(file, 'utf8'));
  const moved = doc.objects.filter((o) => o.category === category);
  if (moved.length !== 1) throw new Error(`${world} has ${moved.length} objects of "${category}"`);
  const o = moved[0];
  const dx = to.x - o.pose.x;
  const dy = to.y - o.pose.y;
  o.footprint = o.footprint.map(([x, y]) => [x + dx, y + dy]);
  Object.assign(o.pose, {x: to.x, y: to.y, z: to.z_min});
  Object.assign(o, {z_min: to.z_min, z_max: to.z_max});
  fs.writeFileSync(file, JSON.stringify(doc, null, 1));
  return copy;
}
