// The map's layers, each drawn in screen space through the view's worldToScreen().

import {CLUSTER_COLORS, UNSCORED_COLOR, scoreColor} from './colors.js';
import {convexHull, fovPolygon} from './geometry.js';

function polygon(ctx, view, pts) {
  ctx.beginPath();
  pts.forEach((p, i) => {
    const [sx, sy] = view.worldToScreen(p.x, p.y);
    if (i === 0) ctx.moveTo(sx, sy); else ctx.lineTo(sx, sy);
  });
  ctx.closePath();
}

// A grid layer (occupancy or probability) placed by its origin and resolution.
export function drawGrid(ctx, view, layer, alpha = 1) {
  if (!layer || alpha <= 0) return;
  const [x0, y0] = view.worldToScreen(layer.origin.x, layer.origin.y + layer.height * layer.resolution);
  const size = layer.resolution * view.scale;
  ctx.save();
  ctx.globalAlpha = alpha;
  ctx.imageSmoothingEnabled = false;
  ctx.drawImage(layer.canvas, x0, y0, layer.width * size, layer.height * size);
  ctx.restore();
}

// VLPG nodes as short oriented ticks with a dot, coloured by score (grey: not scored).
export function drawNodes(ctx, view, nodes, scores) {
  const len = Math.max(6, 0.15 * view.scale);
  const scored = [];
  for (const n of nodes) if (scores.has(n.id)) scored.push(n);
  ctx.lineWidth = 1.5;
  const mark = (n, color, r) => {
    const [sx, sy] = view.worldToScreen(n.pose.x, n.pose.y);
    ctx.strokeStyle = color;
    ctx.fillStyle = color;
    ctx.beginPath();
    ctx.moveTo(sx, sy);
    ctx.lineTo(sx + len * Math.cos(n.pose.theta), sy - len * Math.sin(n.pose.theta));
    ctx.stroke();
    ctx.beginPath();
    ctx.arc(sx, sy, r, 0, 2 * Math.PI);
    ctx.fill();
  };
  for (const n of nodes) if (!scores.has(n.id)) mark(n, UNSCORED_COLOR, 1.5);
  // Best scores drawn last, on top.
  scored.sort((a, b) => scores.get(a.id) - scores.get(b.id));
  for (const n of scored) mark(n, scoreColor(scores.get(n.id)), 2.5);
}

// DBSCAN clusters of the query as padded hulls, ranked colours; the best guess's FOV dashed.
export function drawClusters(ctx, view, clusters) {
  clusters.forEach((c, i) => {
    const color = CLUSTER_COLORS[i % CLUSTER_COLORS.length];
    const pad = 0.15;
    const pts = [];
    for (const m of c.members) {
      for (let a = 0; a < 8; ++a) {
        pts.push({x: m.pose.x + pad * Math.cos((a * Math.PI) / 4), y: m.pose.y + pad * Math.sin((a * Math.PI) / 4)});
      }
    }
    polygon(ctx, view, convexHull(pts));
    ctx.strokeStyle = color;
    ctx.lineWidth = i === 0 ? 2.5 : 1.5;
    ctx.setLineDash([]);
    ctx.stroke();
    if (i === 0 && c.best_viewpoint) {
      polygon(ctx, view, fovPolygon(c.best_viewpoint, view.occupancy?.blocked));
      ctx.fillStyle = 'rgba(214, 39, 40, 0.08)';
      ctx.fill();
      ctx.setLineDash([6, 4]);
      ctx.stroke();
      ctx.setLineDash([]);
    }
  });
}

// Room names (large) and object categories (small) at their positions, from GET /api/v1/graph.
export function drawLabels(ctx, view, labels) {
  if (!labels) return;
  ctx.save();
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.lineJoin = 'round';
  const text = (t, x, y, font, color) => {
    const [sx, sy] = view.worldToScreen(x, y);
    ctx.font = font;
    ctx.lineWidth = 3;
    ctx.strokeStyle = 'rgba(255, 255, 255, 0.85)';
    ctx.strokeText(t, sx, sy);
    ctx.fillStyle = color;
    ctx.fillText(t, sx, sy);
  };
  if (view.scale >= 25) {
    for (const o of labels.objects) text(o.category, o.x, o.y, '11px system-ui, sans-serif', '#3a4049');
  }
  for (const r of labels.rooms) text(r.name, r.x, r.y, '600 14px system-ui, sans-serif', '#1f5fbf');
  ctx.restore();
}

// A scale bar at the lower left: the longest of 0.5, 1, 2, 5 or 10 m that fits in 120 px.
export function drawScaleBar(ctx, view) {
  const metres = [10, 5, 2, 1, 0.5].find((m) => m * view.scale <= 120) ?? 0.5;
  const px = metres * view.scale;
  const x0 = 12;
  const y0 = view.canvas.clientHeight - 14;
  ctx.save();
  ctx.strokeStyle = '#1d232b';
  ctx.lineWidth = 2;
  ctx.beginPath();
  ctx.moveTo(x0, y0 - 5);
  ctx.lineTo(x0, y0);
  ctx.lineTo(x0 + px, y0);
  ctx.lineTo(x0 + px, y0 - 5);
  ctx.stroke();
  ctx.fillStyle = '#1d232b';
  ctx.font = '12px system-ui, sans-serif';
  ctx.textBaseline = 'bottom';
  ctx.fillText(`${metres} m`, x0 + 4, y0 - 3);
  ctx.restore();
  return metres;
}

export function drawPath(ctx, view, path) {
  if (!path || path.length < 2) return;
  ctx.beginPath();
  path.forEach((p, i) => {
    const [sx, sy] = view.worldToScreen(p.x, p.y);
    if (i === 0) ctx.moveTo(sx, sy); else ctx.lineTo(sx, sy);
  });
  ctx.strokeStyle = '#1f5fbf';
  ctx.lineWidth = 2;
  ctx.setLineDash([8, 5]);
  ctx.stroke();
  ctx.setLineDash([]);
}

export function drawGoal(ctx, view, goal) {
  if (!goal) return;
  const [sx, sy] = view.worldToScreen(goal.x, goal.y);
  ctx.strokeStyle = '#1f5fbf';
  ctx.lineWidth = 2.5;
  ctx.beginPath();
  ctx.arc(sx, sy, 8, 0, 2 * Math.PI);
  ctx.moveTo(sx, sy);
  ctx.lineTo(sx + 18 * Math.cos(goal.theta), sy - 18 * Math.sin(goal.theta));
  ctx.stroke();
}

// An exploration's frontiers: an orange ring per cluster (grey when unreachable), sized by length.
export function drawFrontiers(ctx, view, frontiers) {
  if (!frontiers) return;
  for (const f of frontiers) {
    const [sx, sy] = view.worldToScreen(f.x, f.y);
    ctx.beginPath();
    ctx.arc(sx, sy, Math.max(4, Math.min(14, 2 + 2 * f.length_m)), 0, 2 * Math.PI);
    ctx.strokeStyle = f.reachable ? '#e07b00' : '#9aa0a6';
    ctx.lineWidth = 2;
    ctx.stroke();
  }
}

export function drawTrail(ctx, view, trail) {
  if (trail.length < 2) return;
  ctx.beginPath();
  trail.forEach((p, i) => {
    const [sx, sy] = view.worldToScreen(p.x, p.y);
    if (i === 0) ctx.moveTo(sx, sy); else ctx.lineTo(sx, sy);
  });
  ctx.strokeStyle = 'rgba(0, 128, 96, 0.7)';
  ctx.lineWidth = 2;
  ctx.stroke();
}

// The robot: FOV cone, a disc of its 0.2 m radius and a heading line.
export function drawRobot(ctx, view, pose) {
  if (!pose) return;
  polygon(ctx, view, fovPolygon(pose, view.occupancy?.blocked));
  ctx.fillStyle = 'rgba(0, 150, 110, 0.14)';
  ctx.fill();
  ctx.strokeStyle = 'rgba(0, 120, 90, 0.8)';
  ctx.lineWidth = 1;
  ctx.stroke();
  const [sx, sy] = view.worldToScreen(pose.x, pose.y);
  const r = Math.max(6, 0.2 * view.scale);
  ctx.beginPath();
  ctx.arc(sx, sy, r, 0, 2 * Math.PI);
  ctx.fillStyle = '#00966e';
  ctx.fill();
  ctx.strokeStyle = '#ffffff';
  ctx.lineWidth = 2;
  ctx.beginPath();
  ctx.moveTo(sx, sy);
  ctx.lineTo(sx + r * 1.6 * Math.cos(pose.theta), sy - r * 1.6 * Math.sin(pose.theta));
  ctx.stroke();
}
