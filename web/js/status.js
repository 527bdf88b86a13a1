// The connection badge, the stale-data badge (age of the latest robot pose) and the robot badge
// (which robot missions run on: the in-process simulator or the robot link's).

const STALE_AFTER_MS = 2000;  // Pose streams at 10 Hz; two seconds without one is stale.

export class StaleIndicator {
  constructor(staleBadge, connectionBadge) {
    this.staleBadge = staleBadge;
    this.connectionBadge = connectionBadge;
    this.lastPoseAt = null;
    setInterval(() => this.update(), 500);
  }

  pose() {
    this.lastPoseAt = performance.now();
    this.update();
  }

  connection(state, detail) {
    this.connectionBadge.dataset.state = state;
    this.connectionBadge.textContent = state === 'open' ? 'live stream' : state;
    this.connectionBadge.title = detail || '';
  }

  update() {
    const b = this.staleBadge;
    if (this.lastPoseAt === null) {
      [b.dataset.state, b.textContent] = ['none', 'pose: none yet'];
      return;
    }
    const age = performance.now() - this.lastPoseAt;
    if (age < STALE_AFTER_MS) {
      [b.dataset.state, b.textContent] = ['live', 'pose: live'];
    } else {
      [b.dataset.state, b.textContent] = ['stale', `pose: stale ${(age / 1000).toFixed(0)} s`];
    }
  }
}

const ROBOT_POLL_MS = 2000;

export class RobotBadge {
  // 'fetchRobot' resolves to GET /api/v1/robot's body.
  constructor(badge, fetchRobot) {
    this.badge = badge;
    this.fetchRobot = fetchRobot;
    this.poll();
    setInterval(() => this.poll(), ROBOT_POLL_MS);
  }

  async poll() {
    const b = this.badge;
    try {
      const r = await this.fetchRobot();
      if (r.mode === 'sim') {
        [b.dataset.state, b.textContent] = ['live', 'robot: simulated'];
        b.title = 'missions drive the in-process simulated robot';
      } else if (r.connected) {
        [b.dataset.state, b.textContent] = ['live', `robot: ${r.name}`];
        b.title = `remote robot on the link (session ${r.session}; ${r.capabilities.join(', ')})`;
      } else {
        [b.dataset.state, b.textContent] = ['stale', 'robot: not connected'];
        b.title = 'no robot on the link: missions are refused until one connects';
      }
    } catch (e) {
      [b.dataset.state, b.textContent] = ['closed', 'robot: ?'];
      b.title = e.message;
    }
  }
}
