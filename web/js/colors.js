// Colour scales: node scores (viridis, colour-blind safe) and the probability heatmap (a
// transparent-to-hot ramp, so low p_l leaves the map readable under it).

const VIRIDIS = [[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]];
const HEAT = [[49, 54, 149, 0], [69, 117, 180, 90], [254, 224, 144, 170], [244, 109, 67, 220],
              [165, 0, 38, 255]];

function ramp(stops, t) {
  const x = Math.min(1, Math.max(0, t)) * (stops.length - 1);
  const i = Math.min(stops.length - 2, Math.floor(x));
  const f = x - i;
  return stops[i].map((v, k) => Math.round(v + (stops[i + 1][k] - v) * f));
}

export function scoreColor(p) {
  const [r, g, b] = ramp(VIRIDIS, p);
  return `rgb(${r},${g},${b})`;
}

export const UNSCORED_COLOR = '#8a9099';

// 256 RGBA entries for p_l bytes 0..255.
export const HEAT_LUT = (() => {
  const lut = new Uint8ClampedArray(256 * 4);
  for (let i = 0; i < 256; ++i) lut.set(ramp(HEAT, i / 255), i * 4);
  return lut;
})();

export function drawHeatLegend(canvas) {
  const ctx = canvas.getContext('2d');
  const img = ctx.createImageData(canvas.width, canvas.height);
  for (let x = 0; x < canvas.width; ++x) {
    const i = Math.round((x / (canvas.width - 1)) * 255) * 4;
    for (let y = 0; y < canvas.height; ++y) {
      const o = (y * canvas.width + x) * 4;
      // Shown over white so the ramp's transparency reads as the colour on the map.
      const a = HEAT_LUT[i + 3] / 255;
      for (let c = 0; c < 3; ++c) img.data[o + c] = HEAT_LUT[i + c] * a + 255 * (1 - a);
      img.data[o + 3] = 255;
    }
  }
  ctx.putImageData(img, 0, 0);
}

export const CLUSTER_COLORS = ['#d62728', '#1f77b4', '#ff7f0e', '#2ca02c', '#9467bd', '#8c564b'];
