// Plane geometry for the map layers, in metres and radians (map frame).

// The camera the FOVs are drawn with: GET /api/v1/graph "camera" replaces these at start.
export const camera = {hfovDeg: 90, rangeM: 4};

export function setCamera(c) {
  if (c && Number.isFinite(c.hfov_deg) && Number.isFinite(c.range_m)) {
    camera.hfovDeg = c.hfov_deg;
    camera.rangeM = c.range_m;
  }
}

const RAY_STEP_M = 0.05;

// The FOV sector of 'pose' as a polygon, each ray cut at the first point where 'blocked(x, y)'
// (a wall of the occupancy map) is true, as the camera's own raycast sees.
export function fovPolygon(pose, blocked = null, steps = 32) {
  const half = (camera.hfovDeg * Math.PI) / 360;
  const pts = [{x: pose.x, y: pose.y}];
  for (let i = 0; i <= steps; ++i) {
    const a = pose.theta - half + (2 * half * i) / steps;
    const [c, s] = [Math.cos(a), Math.sin(a)];
    let r = camera.rangeM;
    if (blocked) {
      for (let d = RAY_STEP_M; d < camera.rangeM; d += RAY_STEP_M) {
        if (blocked(pose.x + d * c, pose.y + d * s)) {
          r = d;
          break;
        }
      }
    }
    pts.push({x: pose.x + r * c, y: pose.y + r * s});
  }
  return pts;
}

// Convex hull (Andrew's monotone chain) of points {x, y}, counter-clockwise.
export function convexHull(points) {
  const p = [...points].sort((a, b) => a.x - b.x || a.y - b.y);
  if (p.length < 3) return p;
  const cross = (o, a, b) => (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  const lower = [];
  for (const q of p) {
    while (lower.length >= 2 && cross(lower.at(-2), lower.at(-1), q) <= 0) lower.pop();
    lower.push(q);
  }
  const upper = [];
  for (const q of p.reverse()) {
    while (upper.length >= 2 && cross(upper.at(-2), upper.at(-1), q) <= 0) upper.pop();
    upper.push(q);
  }
  return lower.slice(0, -1).concat(upper.slice(0, -1));
}

export const deg = (rad) => (rad * 180) / Math.PI;
