// Explorations: the Explore button (asks first; the bearer token as missions use it) and the
// live exploration: its state, progress figures and end reason here, its frontiers and planned
// path on the map (the 'exploration' stream topic), its nodes as the graph topic inserts them.

import {api} from './api.js';
import {ACTIVE_STATES, TERMINAL_STATES} from './mission_states.js';

const fmt = (v, digits = 1) => (Number.isFinite(v) ? v.toFixed(digits) : '-');

export class Explorations {
  // 'hooks': onLive({frontiers, path, goal}) with what to draw, onEnd() when one ends.
  constructor(dom, hooks) {
    this.dom = dom;
    this.hooks = hooks;
    this.current = null;
    dom.start.addEventListener('click', () => this.start());
    dom.cancel.addEventListener('click', () => this.cancel());
  }

  async init() {
    try {
      const {explorations} = await api.explorations({limit: 1});
      if (explorations.length > 0) this.show(explorations[0]);
    } catch (e) {
      this.showError(`Explorations: ${e.message}`);
    }
  }

  async start() {
    this.showError('');
    const ok = window.confirm('Explore the house now? The robot drives on its own until no place '
                              + 'is left unseen (missions wait behind it).');
    if (!ok) return;
    this.dom.start.disabled = true;
    try {
      this.show(await api.createExploration());
    } catch (e) {
      this.showError(`Explore: ${e.message}`);
    } finally {
      this.dom.start.disabled = false;
    }
  }

  async cancel() {
    if (!this.current) return;
    try {
      this.show(await api.cancelExploration(this.current.id));
    } catch (e) {
      this.showError(`Cancel: ${e.message}`);
    }
  }

  // A streamed 'exploration' message: progress, frontiers, goal and path of the running one.
  live(data) {
    if (!this.current || this.current.id !== data.exploration_id) {
      this.current = {id: data.exploration_id, state: data.state, progress: {}, result: {}};
    }
    this.current.progress = data.progress;
    if (data.state) this.current.state = data.state;
    this.render();
    this.hooks.onLive({frontiers: data.frontiers ?? [], path: data.path ?? [], goal: data.goal});
  }

  // An event of an exploration (stream or REST): its state, and its result when it ended.
  event(e) {
    if (!this.current || this.current.id !== e.exploration_id) {
      this.current = {id: e.exploration_id, progress: {}, result: {}};
    }
    if (e.state) this.current.state = e.state;
    if (e.result) this.current.result = e.result;
    if (e.message && !ACTIVE_STATES.has(e.state)) this.current.reason = e.message;
    this.render();
    if (!ACTIVE_STATES.has(this.current.state)) this.hooks.onEnd();
  }

  // A REST row; one older than what the stream already said (a cancel's "canceling" answer
  // arriving after its "canceled" event) does not undo the end.
  show(row) {
    const cur = this.current;
    if (cur && cur.id === row.id && TERMINAL_STATES.has(cur.state) && !TERMINAL_STATES.has(row.state)) {
      return;
    }
    this.current = {...row};
    this.render();
  }

  render() {
    const d = this.dom;
    const x = this.current;
    d.panel.hidden = !x;
    if (!x) return;
    const active = ACTIVE_STATES.has(x.state);
    d.title.textContent = `Exploration ${x.id}`;
    d.state.textContent = x.state ?? '';
    d.state.dataset.state = x.state ?? '';
    d.cancel.disabled = !active;
    const p = x.progress ?? {};
    d.progress.textContent = `${p.nodes_added ?? 0} nodes added · ${fmt(p.explored_m2)} m² explored · `
      + `${fmt(100 * (p.seen_fraction ?? NaN), 0)}% seen · ${p.frontiers_left ?? 0} frontiers · `
      + `${fmt(p.robot_time_s, 0)} s`;
    d.progress.dataset.nodes = String(p.nodes_added ?? 0);
    d.progress.dataset.robotTime = String(p.robot_time_s ?? 0);
    const r = x.result ?? {};
    const why = r.stop ? `${r.stop}: ${r.reason ?? ''}` : (x.reason ?? '');
    d.reason.textContent = active ? '' : why;
  }

  showError(text) {
    this.dom.error.textContent = text;
    this.dom.error.hidden = !text;
  }
}
