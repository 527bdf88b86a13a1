// The map canvas: holds what is drawn, the view (centre and pixels per metre), and pan / zoom
// with mouse drag and wheel, one- and two-finger touch or the keyboard (arrows pan, + and -
// zoom, 0 fits, Enter shows the popup of the node nearest the centre, Escape hides it). Click a
// node for its popup.

import {drawClusters, drawGoal, drawGrid, drawLabels, drawNodes, drawPath, drawRobot, drawScaleBar,
  drawFrontiers, drawTrail} from './map_layers.js';

const TRAIL_LENGTH = 600;  // Poses kept (60 s at 10 Hz).
const CLICK_SLOP_PX = 5;
const HIT_RADIUS_PX = 10;
const KEY_PAN_PX = 60;
const KEY_ZOOM = 1.25;

export class MapView {
  constructor(canvas, onNodeClick) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.onNodeClick = onNodeClick;
    this.occupancy = null;
    this.heat = null;
    this.heatOpacity = 0.6;
    this.nodes = [];
    this.scores = new Map();
    this.clusters = [];
    this.pose = null;
    this.trail = [];
    this.path = null;
    this.goal = null;
    this.frontiers = null;  // The running exploration's.
    this.labels = null;
    this.cx = 0;
    this.cy = 0;
    this.scale = 40;
    this.pointers = new Map();
    this.userMoved = false;
    this.dirty = false;
    new ResizeObserver(() => this.resize()).observe(canvas);
    this.bindInput();
    this.resize();
  }

  worldToScreen(x, y) {
    const w = this.canvas.clientWidth;
    const h = this.canvas.clientHeight;
    return [w / 2 + (x - this.cx) * this.scale, h / 2 - (y - this.cy) * this.scale];
  }

  screenToWorld(sx, sy) {
    const w = this.canvas.clientWidth;
    const h = this.canvas.clientHeight;
    return [this.cx + (sx - w / 2) / this.scale, this.cy - (sy - h / 2) / this.scale];
  }

  set(fields) {
    Object.assign(this, fields);
    this.redraw();
  }

  setOccupancy(layer) {
    const first = !this.occupancy;
    this.occupancy = layer;
    if (first) this.fit();
    this.redraw();
  }

  addPose(pose) {
    this.pose = pose;
    const last = this.trail.at(-1);
    if (!last || Math.hypot(last.x - pose.x, last.y - pose.y) > 0.02) this.trail.push({x: pose.x, y: pose.y});
    if (this.trail.length > TRAIL_LENGTH) this.trail.splice(0, this.trail.length - TRAIL_LENGTH);
    this.redraw();
  }

  fit() {
    const g = this.occupancy;
    if (!g) return;
    const wm = g.width * g.resolution;
    const hm = g.height * g.resolution;
    this.cx = g.origin.x + wm / 2;
    this.cy = g.origin.y + hm / 2;
    const w = this.canvas.clientWidth || 1;
    const h = this.canvas.clientHeight || 1;
    this.scale = Math.max(1, 0.95 * Math.min(w / wm, h / hm));
    this.userMoved = false;
    this.viewChanged();
  }

  resize() {
    const dpr = window.devicePixelRatio || 1;
    this.canvas.width = Math.max(1, Math.round(this.canvas.clientWidth * dpr));
    this.canvas.height = Math.max(1, Math.round(this.canvas.clientHeight * dpr));
    if (this.userMoved) this.viewChanged(); else this.fit();  // Keep a view the user chose.
  }

  redraw() {
    if (this.dirty) return;
    this.dirty = true;
    requestAnimationFrame(() => {
      this.dirty = false;
      this.draw();
    });
  }

  draw() {
    const ctx = this.ctx;
    const dpr = window.devicePixelRatio || 1;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, this.canvas.width, this.canvas.height);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    drawGrid(ctx, this, this.occupancy);
    drawGrid(ctx, this, this.heat, this.heatOpacity);
    drawClusters(ctx, this, this.clusters);
    drawNodes(ctx, this, this.nodes, this.scores);
    drawFrontiers(ctx, this, this.frontiers);
    drawPath(ctx, this, this.path);
    drawGoal(ctx, this, this.goal);
    drawTrail(ctx, this, this.trail);
    drawRobot(ctx, this, this.pose);
    drawLabels(ctx, this, this.labels);
    const scaleM = drawScaleBar(ctx, this);
    // What was drawn, for the browser tests and for anyone inspecting the page.
    Object.assign(this.canvas.dataset, {
      nodes: String(this.nodes.length), scored: String(this.scores.size),
      clusters: String(this.clusters.length), heat: this.heat ? '1' : '0', pose: this.pose ? '1' : '0',
      trail: String(this.trail.length), path: String(this.path ? this.path.length : 0),
      frontiers: String(this.frontiers ? this.frontiers.length : 0),
      view: `${this.cx},${this.cy},${this.scale}`, scaleBar: String(scaleM),
      labels: String(this.labels ? this.labels.objects.length + this.labels.rooms.length : 0),
    });
  }

  viewChanged() {
    this.onNodeClick(null);
    this.redraw();
  }

  zoomAt(sx, sy, factor) {
    const [wx, wy] = this.screenToWorld(sx, sy);
    this.scale = Math.min(2000, Math.max(2, this.scale * factor));
    this.userMoved = true;
    const [nx, ny] = this.screenToWorld(sx, sy);
    this.cx += wx - nx;
    this.cy += wy - ny;
    this.viewChanged();
  }

  panBy(dx, dy) {
    if (dx === 0 && dy === 0) return;
    this.userMoved = true;
    this.cx -= dx / this.scale;
    this.cy += dy / this.scale;
    this.viewChanged();
  }

  // The node under (sx, sy); of several drawn on one spot (one place, many headings) the
  // best scored, which is also the one drawn on top.
  nodeAt(sx, sy) {
    let best = null;
    let bestKey = Infinity;
    for (const n of this.nodes) {
      const [x, y] = this.worldToScreen(n.pose.x, n.pose.y);
      const d = Math.hypot(x - sx, y - sy);
      if (d > HIT_RADIUS_PX) continue;
      const key = Math.round(d / 3) - (this.scores.get(n.id) ?? -1);
      if (key < bestKey) [best, bestKey] = [n, key];
    }
    return best;
  }

  // The node nearest the view centre, for the keyboard's Enter.
  nodeNearCentre() {
    let best = null;
    let bestD = Infinity;
    for (const n of this.nodes) {
      const d = Math.hypot(n.pose.x - this.cx, n.pose.y - this.cy);
      if (d < bestD) [best, bestD] = [n, d];
    }
    return best;
  }

  onKey(e) {
    const w = this.canvas.clientWidth;
    const h = this.canvas.clientHeight;
    const keys = {
      ArrowLeft: () => this.panBy(KEY_PAN_PX, 0), ArrowRight: () => this.panBy(-KEY_PAN_PX, 0),
      ArrowUp: () => this.panBy(0, KEY_PAN_PX), ArrowDown: () => this.panBy(0, -KEY_PAN_PX),
      '+': () => this.zoomAt(w / 2, h / 2, KEY_ZOOM), '=': () => this.zoomAt(w / 2, h / 2, KEY_ZOOM),
      '-': () => this.zoomAt(w / 2, h / 2, 1 / KEY_ZOOM), 0: () => this.fit(),
      Escape: () => this.onNodeClick(null),
      Enter: () => {
        const n = this.nodeNearCentre();
        if (!n) return;
        const [sx, sy] = this.worldToScreen(n.pose.x, n.pose.y);
        this.onNodeClick(n, sx, sy);
      },
    };
    const action = keys[e.key];
    if (!action) return;
    e.preventDefault();
    action();
  }

  bindInput() {
    const c = this.canvas;
    c.addEventListener('keydown', (e) => this.onKey(e));
    const local = (e) => {
      const r = c.getBoundingClientRect();
      return [e.clientX - r.left, e.clientY - r.top];
    };
    c.addEventListener('wheel', (e) => {
      e.preventDefault();
      const [sx, sy] = local(e);
      this.zoomAt(sx, sy, Math.exp(-e.deltaY * 0.0015));
    }, {passive: false});
    c.addEventListener('pointerdown', (e) => {
      c.setPointerCapture(e.pointerId);
      this.pointers.set(e.pointerId, {p: local(e), start: local(e)});
    });
    c.addEventListener('pointermove', (e) => {
      const ptr = this.pointers.get(e.pointerId);
      if (!ptr) return;
      const now = local(e);
      if (this.pointers.size === 1) {
        this.panBy(now[0] - ptr.p[0], now[1] - ptr.p[1]);
      } else if (this.pointers.size === 2) {
        const other = [...this.pointers.entries()].find(([id]) => id !== e.pointerId)[1].p;
        const before = Math.hypot(ptr.p[0] - other[0], ptr.p[1] - other[1]);
        const after = Math.hypot(now[0] - other[0], now[1] - other[1]);
        this.panBy((now[0] - ptr.p[0]) / 2, (now[1] - ptr.p[1]) / 2);
        if (before > 0) this.zoomAt((now[0] + other[0]) / 2, (now[1] + other[1]) / 2, after / before);
      }
      ptr.p = now;
    });
    const end = (e) => {
      const ptr = this.pointers.get(e.pointerId);
      if (!ptr) return;
      this.pointers.delete(e.pointerId);
      const [sx, sy] = local(e);
      const moved = Math.hypot(sx - ptr.start[0], sy - ptr.start[1]);
      if (e.type === 'pointerup' && this.pointers.size === 0 && moved < CLICK_SLOP_PX) {
        this.onNodeClick(this.nodeAt(sx, sy), sx, sy);
      }
    };
    c.addEventListener('pointerup', end);
    c.addEventListener('pointercancel', end);
  }
}
