// A minimal test harness (TAP-like output, one line per check) and page probes.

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
