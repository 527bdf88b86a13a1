// A minimal test harness (TAP-like output, one line per check) and page probes.

import fs from 'node:fs';
import {createRequire} from 'node:module';
import os from 'node:os';
import path from 'node:path';

// What every browser test takes from its command line and environment: the vlpg-nav binary
// (argv[2] or VLPG_CLI_PATH; exits 2 without one), playwright-core's chromium (from
// VLPG_E2E_NODE_MODULES, default ./node_modules), the artifacts folder (VLPG_E2E_ARTIFACTS,
// created) and Chromium's flags, 'extraFlags' appended.
export function browserHarness(script, extraFlags = []) {
  const cli = process.argv[2] || process.env.VLPG_CLI_PATH;
  if (!cli || !fs.existsSync(cli)) {
    console.error(`usage: node ${script} PATH_TO_VLPG_NAV (or set VLPG_CLI_PATH)`);
    process.exit(2);
  }
  const here = path.dirname(new URL(import.meta.url).pathname);
  const modules = process.env.VLPG_E2E_NODE_MODULES || path.join(here, 'node_modules');
  const {chromium} = createRequire(path.join(modules, 'noop.js'))('playwright-core');
  const artifacts = path.resolve(process.env.VLPG_E2E_ARTIFACTS || path.join(os.tmpdir(), 'vlpg-e2e-artifacts'));
  fs.mkdirSync(artifacts, {recursive: true});
  const flags = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
                 '--disable-component-update', '--disable-sync', '--no-first-run', ...extraFlags];
  return {cli, chromium, artifacts, flags};
}

export class Checks {
  constructor() {
    this.passed = 0;
    this.failed = 0;
    this.n = 0;
  }

  async run(name, fn) {
    const t = Date.now();
    try {
      await fn();
      this.passed += 1;
      console.log(`ok ${++this.n} - ${name} (${((Date.now() - t) / 1000).toFixed(1)} s)`);
    } catch (e) {
      this.fail(name, e);
    }
  }

  fail(name, e) {
    this.failed += 1;
    console.log(`not ok ${++this.n} - ${name}`);
    for (const line of String(e && e.stack ? e.message : e).split('\n')) console.log(`#   ${line}`);
  }

  expect(condition, message) {
    if (!condition) throw new Error(message);
  }
}

// Pixel statistics of a canvas: size, share of non-transparent pixels, number of distinct
// colours (quantized to 4 bits a channel) and a hash of the pixels.
export function canvasStats(page, selector) {
  return page.$eval(selector, (canvas) => {
    const {width, height} = canvas;
    const data = canvas.getContext('2d').getImageData(0, 0, width, height).data;
    let opaque = 0;
    let hash = 2166136261;
    const colours = new Set();
    for (let i = 0; i < data.length; i += 4) {
      if (data[i + 3] > 0) opaque += 1;
      colours.add(((data[i] >> 4) << 12) | ((data[i + 1] >> 4) << 8) | ((data[i + 2] >> 4) << 4) | (data[i + 3] >> 4));
      if (i % 64 === 0) hash = Math.imul(hash ^ (data[i] + 3 * data[i + 1] + 7 * data[i + 2] + 11 * data[i + 3]), 16777619);
    }
    return {width, height, opaqueShare: opaque / (width * height), colours: colours.size, hash};
  });
}
