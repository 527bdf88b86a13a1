// A stand-in for Nav2 on the test robot: what a goal_pose robot does with /goal_pose. It plans
// with A* on the robot's own map (cells within the robot's radius + margin of an obstacle or of
// unknown space are blocked), follows the path with a pure-pursuit controller, turns to the
// goal's heading and stops. Only the service under test talks to it, over the bridge.
const RADIUS_M = 0.3;      // Robot radius (0.2 m) and a margin.
const LOOKAHEAD_M = 0.35;
const V_MAX = 0.4;         // m/s, within the simulated robot's limits.
const W_MAX = 1.2;         // rad/s.
const ARRIVED_M = 0.08;
const ARRIVED_RAD = 0.08;

const wrap = (a) => Math.atan2(Math.sin(a), Math.cos(a));

export class Nav2StandIn {
  setMap(g) {
    this.g = g;
    const cells = new Int8Array(Buffer.from(g.data, "base64"));
    const r = Math.ceil(RADIUS_M / g.resolution);
    this.blocked = new Uint8Array(g.width * g.height);
    for (let y = 0; y < g.height; y += 1) {
      for (let x = 0; x < g.width; x += 1) {
        const v = cells[y * g.width + x];
        if (v >= 0 && v < 50) continue;
        for (let dy = -r; dy <= r; dy += 1) {
          for (let dx = -r; dx <= r; dx += 1) {
            const nx = x + dx;
            const ny = y + dy;
            if (dx * dx + dy * dy <= r * r && nx >= 0 && ny >= 0 && nx < g.width && ny < g.height) {
              this.blocked[ny * g.width + nx] = 1;
            }
          }
        }
      }
    }
  }

  #cell(p) {
    return [Math.floor((p.x - this.g.origin.x) / this.g.resolution),
            Math.floor((p.y - this.g.origin.y) / this.g.resolution)];
  }

  #centre(i) {
    const x = i % this.g.width;
    const y = Math.floor(i / this.g.width);
    return { x: this.g.origin.x + (x + 0.5) * this.g.resolution, y: this.g.origin.y + (y + 0.5) * this.g.resolution };
  }

  // A* over 8-connected free cells; the start may lie in the inflation (the robot is there).
  #plan(from, to) {
    const { width, height } = this.g;
    const [sx, sy] = this.#cell(from);
    const [gx, gy] = this.#cell(to);
    const start = sy * width + sx;
    const goal = gy * width + gx;
    const cost = new Float64Array(width * height).fill(Infinity);
    const parent = new Int32Array(width * height).fill(-1);
    const open = [[0, start]];
    cost[start] = 0;
    const h = (i) => Math.hypot((i % width) - gx, Math.floor(i / width) - gy);
    while (open.length) {
      let best = 0;
      for (let k = 1; k < open.length; k += 1) if (open[k][0] < open[best][0]) best = k;
      const [, i] = open.splice(best, 1)[0];
      if (i === goal) break;
      const x = i % width;
      const y = Math.floor(i / width);
      for (let dy = -1; dy <= 1; dy += 1) {
        for (let dx = -1; dx <= 1; dx += 1) {
          const nx = x + dx;
          const ny = y + dy;
          if ((!dx && !dy) || nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
          const n = ny * width + nx;
          if (this.blocked[n] && n !== goal) continue;
          const c = cost[i] + Math.hypot(dx, dy);
          if (c < cost[n]) {
            cost[n] = c;
            parent[n] = i;
            open.push([c + h(n), n]);
          }
        }
      }
    }
    if (parent[goal] < 0 && goal !== start) return null;
    const path = [];
    for (let i = goal; i !== -1; i = parent[i]) path.unshift(this.#centre(i));
    return path;
  }

  setGoal(goal, pose) {
    this.goal = goal;
    this.path = this.g ? this.#plan(pose, goal) : null;
    this.turning = false;
  }

  // The velocity for the robot at 'pose' (map frame), or null without a goal.
  command(pose) {
    if (!this.goal) return null;
    if (!this.path) return { v: 0, w: 0 };
    const toGoal = Math.hypot(this.goal.x - pose.x, this.goal.y - pose.y);
    if (toGoal < ARRIVED_M || this.turning) {
      this.turning = true;
      const e = wrap(this.goal.theta - pose.theta);
      if (Math.abs(e) < ARRIVED_RAD) {
        this.goal = null;
        return { v: 0, w: 0 };
      }
      return { v: 0, w: Math.max(-W_MAX, Math.min(W_MAX, 2 * e)) };
    }
    while (this.path.length > 1 && Math.hypot(this.path[0].x - pose.x, this.path[0].y - pose.y) < LOOKAHEAD_M) {
      this.path.shift();
    }
    const target = this.path[0];
    const e = wrap(Math.atan2(target.y - pose.y, target.x - pose.x) - pose.theta);
    const v = Math.abs(e) > 0.6 ? 0 : Math.min(V_MAX, toGoal) * Math.cos(e);
    return { v, w: Math.max(-W_MAX, Math.min(W_MAX, 2.5 * e)) };
  }
}
