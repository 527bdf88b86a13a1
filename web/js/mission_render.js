// DOM rendering of missions: the current mission's header, result, timeline; the past list.

import {deg} from './geometry.js';
import {ACTIVE_STATES} from './mission_states.js';

const fmt = (v, digits, unit = '') => (typeof v === 'number' && Number.isFinite(v) ? `${v.toFixed(digits)}${unit}` : 'n/a');

function el(tag, {dataset, ...props} = {}, ...children) {
  const e = document.createElement(tag);
  Object.assign(e, props);
  Object.assign(e.dataset, dataset || {});
  for (const c of children) e.append(c);
  return e;
}

export function renderHeader(dom, mission) {
  dom.title.textContent = mission ? `#${mission.id} ${mission.object || mission.text}` : 'No mission yet';
  dom.title.title = mission ? mission.text : '';
  dom.state.textContent = mission ? mission.state : '';
  dom.state.dataset.state = mission ? mission.state : '';
  dom.cancel.disabled = !mission || !['accepted', 'executing'].includes(mission.state);
  let reason = mission && mission.reason ? mission.reason : '';
  if (mission && mission.state === 'accepted' && mission.queue_position > 0) {
    reason = `queued behind ${mission.queue_position} mission(s)`;
  }
  dom.reason.textContent = reason;
}

// The final result of an ended mission (GET /api/v1/missions/{id} "result").
export function renderResult(dl, mission) {
  dl.replaceChildren();
  const r = mission && !ACTIVE_STATES.has(mission.state) ? mission.result : null;
  if (!r || Object.keys(r).length === 0) {
    dl.hidden = true;
    return;
  }
  const p = r.final_pose;
  // Null where nothing was in view: an angle to an unseen object means nothing.
  const rows = [
    ['answer', r.summary ?? mission.reason ?? ''],
    ['angular error', r.angular_error_deg == null ? 'none (not in view)' : fmt(r.angular_error_deg, 1, '°')],
    ['SAE', r.sae == null ? 'none (not in view)' : fmt(r.sae, 3)],
    ['pixel error', fmt(r.pixel_error_px, 0, ' px')],
    ['final pose', p ? `${fmt(p.x, 2)}, ${fmt(p.y, 2)} m, ${fmt(deg(p.theta), 0, '°')}` : 'n/a'],
    ['replans', String(r.replans ?? 'n/a')],
    ['clusters tried', String(r.clusters_tried ?? 'n/a')],
    ['duration', fmt(r.duration_s, 1, ' s')],
  ];
  for (const [k, v] of rows) {
    dl.append(el('dt', {textContent: k}), el('dd', {textContent: v, className: `r-${k.replace(/ /g, '-')}`}));
  }
  dl.hidden = false;
}

// 'events': normalized events {seq, type, stamp, message, ...} of one mission, any order.
export function renderTimeline(ol, events) {
  const sorted = [...events].sort((a, b) => a.seq - b.seq);
  const stamped = sorted.find((e) => Number.isFinite(e.stamp));
  const t0 = stamped ? stamped.stamp : 0;
  ol.replaceChildren(...sorted.map((e) => el('li', {dataset: {type: e.type, seq: String(e.seq)}},
    el('span', {className: 't', textContent: Number.isFinite(e.stamp) ? `+${fmt(e.stamp - t0, 1, ' s')}` : '·'}),
    el('span', {className: 'type', textContent: e.type}),
    el('span', {textContent: e.message || (e.object ? `object "${e.object}"` : '')}))));
  ol.scrollTop = ol.scrollHeight;
}

export function renderList(ul, missions, onSelect) {
  ul.replaceChildren(...missions.map((m) => {
    const b = el('button', {type: 'button', title: m.text},
      el('span', {textContent: `#${m.id}`}),
      el('span', {className: 'text', textContent: m.text}),
      el('span', {className: 'state', textContent: m.state, dataset: {state: m.state}}));
    b.addEventListener('click', () => onSelect(m.id));
    return el('li', {dataset: {id: String(m.id), state: m.state}}, b);
  }));
}
