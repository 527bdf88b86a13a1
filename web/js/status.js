// The connection badge and the stale-data badge (age of the latest robot pose).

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
