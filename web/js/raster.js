// Grids from the API drawn into offscreen canvases, one pixel per cell. Both grids are
// row-major from the lower-left cell, so grid row y becomes image row height - 1 - y.

import {HEAT_LUT} from './colors.js';

export function decodeBase64(text) {
  const bin = atob(text);
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; ++i) out[i] = bin.charCodeAt(i);
  return out;
}

function gridCanvas(width, height, paint) {
  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  const ctx = canvas.getContext('2d');
  const img = ctx.createImageData(width, height);
  for (let y = 0; y < height; ++y) {
    for (let x = 0; x < width; ++x) paint(y * width + x, ((height - 1 - y) * width + x) * 4, img.data);
  }
  ctx.putImageData(img, 0, 0);
  return canvas;
}

// GET /api/v1/map: {"width","height","resolution","origin","encoding":"base64-int8","data"}
// with cells -1 (unknown) or 0..100 (occupancy percent).
export function occupancyLayer(map) {
  const cells = decodeBase64(map.data);
  const canvas = gridCanvas(map.width, map.height, (i, o, px) => {
    const v = cells[i] > 127 ? cells[i] - 256 : cells[i];
    const rgb = v < 0 ? [213, 216, 220] : v >= 65 ? [43, 47, 54] : [255 - v, 255 - v, 255 - v];
    px.set(rgb, o);
    px[o + 3] = 255;
  });
  const {width, height, resolution, origin} = map;
  // Whether the map point (x, y) is an occupied cell: where a camera ray stops.
  const blocked = (x, y) => {
    const cx = Math.floor((x - origin.x) / resolution);
    const cy = Math.floor((y - origin.y) / resolution);
    if (cx < 0 || cy < 0 || cx >= width || cy >= height) return true;
    const v = cells[cy * width + cx];
    return v >= 65 && v <= 127;
  };
  return {canvas, width, height, resolution, origin, blocked};
}

// A probability map (stream topic "map" with kind "probability", or the REST JSON whose p_l
// is either that base64 string or an array of floats in [0, 1]).
export function probabilityLayer(pm) {
  const bytes = typeof pm.p_l === 'string' ? decodeBase64(pm.p_l)
                                            : Uint8Array.from(pm.p_l, (p) => Math.round(p * 255));
  if (bytes.length !== pm.width * pm.height) throw new Error('p_l size does not match width * height');
  let max = 0;
  for (const b of bytes) if (b > max) max = b;
  const canvas = gridCanvas(pm.width, pm.height, (i, o, px) => {
    px.set(HEAT_LUT.subarray(bytes[i] * 4, bytes[i] * 4 + 4), o);
  });
  return {canvas, width: pm.width, height: pm.height, resolution: pm.resolution, origin: pm.origin,
          missionId: pm.mission_id ?? null, max: max / 255};
}
