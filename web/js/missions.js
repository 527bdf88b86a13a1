// Missions: the query box, the current mission (state, cancel, timeline, result) and the past
// list. Events come from the stream and from REST resyncs, and are merged by seq.

import {api} from './api.js';
import {renderHeader, renderList, renderResult, renderTimeline} from './mission_render.js';
import {ACTIVE_STATES, TERMINAL_STATES} from './mission_states.js';

const LIST_LIMIT = 20;

// A stored event row {seq, mission_id, stamp, type, payload} in the stream's flat shape.
export function eventFromRow(row) {
  return {...row.payload, seq: row.seq, mission_id: row.mission_id, type: row.type,
          stamp: row.payload && row.payload.stamp !== undefined ? row.payload.stamp : row.stamp};
}

export class Missions {
  // 'hooks': onCurrent(mission, changed) when the shown mission changes or updates,
  // onEvent(event) for each new event of the shown mission, onHistory(mission) once a
  // selected mission's stored events are loaded.
  constructor(dom, hooks) {
    this.dom = dom;
    this.hooks = hooks;
    this.current = null;
    this.list = [];
    this.events = new Map();  // mission id -> Map(seq -> event).
    this.following = null;
    dom.form.addEventListener('submit', (e) => {
      e.preventDefault();
      this.start(dom.query.value.trim());
    });
    dom.cancel.addEventListener('click', () => this.cancel());
  }

  async start(text) {
    this.showError('');
    if (!text) return;
    this.dom.start.disabled = true;
    try {
      const m = await api.createMission(text);
      this.dom.query.value = '';
      this.show(m);
      this.loadEvents(m.id);
      this.refreshList();
    } catch (e) {
      const why = e.code === 'no_object_phrase' ? `No object found in "${text}". Try "view the stove".`
        : e.status === 409 ? `The robot is busy: ${e.message}` : e.message;
      this.showError(why);
    } finally {
      this.dom.start.disabled = false;
    }
  }

  async cancel() {
    if (!this.current) return;
    this.dom.cancel.disabled = true;
    try {
      this.show(await api.cancelMission(this.current.id));
    } catch (e) {
      this.showError(`Cancel failed: ${e.message}`);
      renderHeader(this.dom, this.current);
    }
  }

  showError(text) {
    this.dom.error.textContent = text;
    this.dom.error.hidden = !text;
  }

  // Shows 'mission' (its JSON) as the current one.
  show(mission) {
    const changed = !this.current || this.current.id !== mission.id;
    this.current = {...(changed ? {} : this.current), ...mission};
    renderHeader(this.dom, this.current);
    renderResult(this.dom.result, this.current);
    if (changed) renderTimeline(this.dom.timeline, this.eventsOf(mission.id));
    this.hooks.onCurrent(this.current, changed);
    const row = this.list.find((m) => m.id === mission.id);
    if (row && row.state !== mission.state) {
      row.state = mission.state;
      renderList(this.dom.list, this.list, (id) => this.select(id));
    }
  }

  async select(id) {
    try {
      this.show(await api.mission(id));
      await this.loadEvents(id);
      if (this.current && this.current.id === id) this.hooks.onHistory(this.current);
    } catch (e) {
      this.showError(e.message);
    }
  }

  eventsOf(id) {
    return [...(this.events.get(id) || new Map()).values()];
  }

  // Merges one event (flat stream shape with seq); returns false when it was known.
  add(event) {
    if (!this.events.has(event.mission_id)) this.events.set(event.mission_id, new Map());
    const known = this.events.get(event.mission_id);
    const old = known.get(event.seq);
    if (old) {
      // Some streamed events carry no stamp; the stored row of the same seq does.
      if (!Number.isFinite(old.stamp) && Number.isFinite(event.stamp)) {
        old.stamp = event.stamp;
        if (this.current && this.current.id === event.mission_id) {
          renderTimeline(this.dom.timeline, this.eventsOf(event.mission_id));
        }
      }
      return false;
    }
    known.set(event.seq, event);
    const cur = this.current;
    if (cur && cur.id === event.mission_id) {
      renderTimeline(this.dom.timeline, this.eventsOf(cur.id));
      this.hooks.onEvent(event);
      if (event.state && event.state !== cur.state && ACTIVE_STATES.has(cur.state)) {
        this.show({id: cur.id, state: event.state});
      }
    } else if ((!cur || (!ACTIVE_STATES.has(cur.state) && event.type === 'accepted')) &&
               this.following !== event.mission_id) {
      this.following = event.mission_id;  // Started elsewhere while nothing runs here: follow it.
      this.select(event.mission_id);
    }
    const over = TERMINAL_STATES.has(event.type) || (event.state && !ACTIVE_STATES.has(event.state));
    if (over) this.ended(event.mission_id);
    else if (event.type === 'accepted') this.refreshList();
    return true;
  }

  async ended(id) {
    if (this.current && this.current.id === id) {
      try {
        this.show(await api.mission(id));
        await this.loadEvents(id);
      } catch (e) {
        this.showError(e.message);
      }
    }
    this.refreshList();
  }

  async loadEvents(id) {
    try {
      for (let after = 0; ;) {
        const {events} = await api.missionEvents(id, after);
        for (const row of events) this.add(eventFromRow(row));
        if (events.length === 0) break;
        after = events.at(-1).seq;
      }
    } catch (e) {
      this.showError(`Events of mission ${id}: ${e.message}`);
    }
  }

  async refreshList() {
    try {
      const {missions} = await api.missions({limit: LIST_LIMIT});
      this.list = missions;
      renderList(this.dom.list, missions, (id) => this.select(id));
      return missions;
    } catch (e) {
      this.showError(`Missions: ${e.message}`);
      return [];
    }
  }

  // First load: the list, and the active mission (else the newest) as the current one.
  async init() {
    const missions = await this.refreshList();
    const shown = missions.find((m) => ACTIVE_STATES.has(m.state)) || missions[0];
    if (shown && !this.current) await this.select(shown.id);
  }
}
