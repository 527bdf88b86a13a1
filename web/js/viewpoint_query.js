// Scores of the VLPG for the current mission's object, from POST /api/v1/viewpoints: the
// default-k query gives the clusters and the best guess the mission starts from; a wide query
// (min_probability 0) colours as many nodes as the service lets one request rank.

import {api} from './api.js';

const WIDE_K = 500;  // The service's default max_k.

export class ViewpointQuery {
  constructor(mapView, legend) {
    this.mapView = mapView;
    this.legend = legend;
    this.object = null;
    this.generation = 0;
  }

  rerun() {
    if (this.object) this.run(this.object);
  }

  async run(object) {
    this.object = object || null;
    const gen = ++this.generation;
    if (!object) {
      this.mapView.set({scores: new Map(), clusters: []});
      this.legend.textContent = '';
      return;
    }
    try {
      const k = Math.max(1, Math.min(WIDE_K, this.mapView.nodes.length));
      const [ranked, wide] = await Promise.all([api.viewpoints(object), api.viewpoints(object, k, 0)]);
      if (gen !== this.generation) return;
      const scores = new Map();
      for (const c of wide.clusters) for (const m of c.members) scores.set(m.id, m.probability);
      for (const n of wide.noise) scores.set(n.id, n.probability);
      this.mapView.set({scores, clusters: ranked.clusters});
      this.legend.textContent = `nodes: p(${object}), top ${scores.size}; ` +
        `${ranked.clusters.length} cluster(s)`;
    } catch (e) {
      if (gen === this.generation) this.legend.textContent = `viewpoints for "${object}": ${e.message}`;
    }
  }
}
