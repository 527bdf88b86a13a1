// Plane geometry for the map layers, in metres and radians (map frame).

export const FOV_DEG = 90;     // The camera's horizontal field of view.
export const FOV_RANGE_M = 4;  // Its range, as in the service's default fov_range_m.

// The FOV sector of 'pose' as a polygon (unclipped by walls).
export function fovPolygon(pose, rangeM = FOV_RANGE_M, fovDeg = FOV_DEG, steps = 16) {
  const half = (fovDeg * Math.PI) / 360;
  const pts = [{x: pose.x, y: pose.y}];
  for (let i = 0; i <= steps; ++i) {
    const a = pose.theta - half + (2 * half * i) / steps;
    pts.push({x: pose.x + rangeM * Math.cos(a), y: pose.y + rangeM * Math.sin(a)});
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
