// Wires the dashboard: REST loads, the stream, the map, the camera and the missions panel.

import {allNodes, api} from './api.js';
import {CameraView} from './camera.js';
import {drawHeatLegend} from './colors.js';
import {Explorations} from './explorations.js';
import {deg, setCamera} from './geometry.js';
import {MapView} from './map_view.js';
import {ACTIVE_STATES} from './mission_states.js';
import {Missions, eventFromRow} from './missions.js';
import {occupancyLayer, probabilityLayer} from './raster.js';
import {Stream} from './stream.js';
import {RobotBadge, StaleIndicator} from './status.js';
import {ViewpointQuery} from './viewpoint_query.js';

const $ = (id) => document.getElementById(id);
const GRAPH_RELOAD_DELAY_MS = 2000;

const popup = $('node-popup');
const mapView = new MapView($('map'), showNodePopup);
const camera = new CameraView($('camera'), $('camera-info'));
const stale = new StaleIndicator($('stale'), $('connection'));
new RobotBadge($('robot'), api.robot);  // eslint-disable-line no-new
const query = new ViewpointQuery(mapView, $('score-legend'));

function showNodePopup(node, sx, sy) {
  if (!node) {
    popup.hidden = true;
    return;
  }
  const score = mapView.scores.get(node.id);
  popup.replaceChildren();
  const lines = [
    `node ${node.id}`,
    `x ${node.pose.x.toFixed(2)} m, y ${node.pose.y.toFixed(2)} m`,
    `heading ${deg(node.pose.theta).toFixed(0)}°`,
    score === undefined ? 'score: not among the top k' : `p(${query.object}) ${score.toFixed(3)}`,
  ];
  for (const l of lines) popup.append(Object.assign(document.createElement('div'), {textContent: l}));
  popup.style.left = `${Math.min(sx + 12, mapView.canvas.clientWidth - 180)}px`;
  popup.style.top = `${Math.max(0, sy - 10)}px`;
  popup.hidden = false;
}

const missions = new Missions({
  form: $('mission-form'), query: $('query'), start: $('start'), error: $('query-error'),
  title: $('mission-title'), state: $('mission-state'), cancel: $('cancel'),
  reason: $('mission-reason'), result: $('mission-result'), timeline: $('timeline'),
  list: $('past-missions'),
}, {
  onCurrent(mission, changed) {
    if (ACTIVE_STATES.has(mission.state)) camera.release(); else camera.hold(mission);
    markPendingDetections();
    if (!changed) return;
    showNodePopup(null);
    mapView.set({path: null, goal: null, heat: null});
    $('heat-key').hidden = true;
    query.run(mission.object);
  },
  onHistory(mission) {
    if (!ACTIVE_STATES.has(mission.state)) loadProbabilityMap(mission.id);
  },
  onEvent(event) {
    if (event.goal) mapView.set({goal: event.goal});
    if (event.path) mapView.set({path: event.path});
    if (event.probability_map) showHeat({...event.probability_map, mission_id: event.mission_id});
    markPendingDetections();
  },
});

const explorations = new Explorations({
  start: $('explore'), cancel: $('exploration-cancel'), panel: $('exploration'),
  title: $('exploration-title'), state: $('exploration-state'), progress: $('exploration-progress'),
  reason: $('exploration-reason'), error: $('exploration-error'),
}, {
  onLive: ({frontiers, path, goal}) => mapView.set({frontiers, path, goal}),
  onEnd: () => mapView.set({frontiers: null, path: null, goal: null}),
});

// "detected" waits in the timeline until the camera panel has drawn that mission's box: the
// event is recorded at once, the frame with the box streams a moment later.
const boxShown = new Set();
function markPendingDetections() {
  const cur = missions.current;
  const pending = cur && ACTIVE_STATES.has(cur.state) && !boxShown.has(cur.id);
  for (const li of $('timeline').querySelectorAll('li[data-type="detected"]')) {
    if (pending) li.dataset.pending = '1'; else delete li.dataset.pending;
  }
}
camera.onBox = () => {
  if (missions.current) boxShown.add(missions.current.id);
  markPendingDetections();
};

function showHeat(pm) {
  try {
    mapView.set({heat: probabilityLayer(pm)});
    $('heat-key').hidden = false;
  } catch (e) {
    $('score-legend').textContent = `probability map unusable: ${e.message}`;
  }
}

// An ended mission's last probability map; only missions that ran the local search have one.
async function loadProbabilityMap(id) {
  const searched = missions.eventsOf(id).some((e) => e.type === 'replan' || e.probability_map);
  if (!searched) return;
  try {
    const pm = await api.probabilityMap(id);
    if (missions.current && missions.current.id === id) showHeat({...pm, mission_id: id});
  } catch {
    // None stored: nothing to overlay.
  }
}

// The objects the world knows, near the query box: a datalist for typing, buttons to click.
function showAskable(objects) {
  const names = [...new Set(objects.map((o) => o.category))].sort();
  $('askable-objects').replaceChildren(...names.map((n) => Object.assign(document.createElement('option'), {value: `view the ${n}`})));
  $('askable-list').replaceChildren(...names.map((n) => {
    const b = Object.assign(document.createElement('button'), {type: 'button', textContent: n});
    b.addEventListener('click', () => {
      $('query').value = `view the ${n}`;
      $('query').focus();
    });
    return b;
  }));
  $('askable').dataset.count = String(names.length);
}

let graphTimer = null;
async function loadGraph() {
  const [summary, nodes] = await Promise.all([api.graph(), allNodes()]);
  $('graph-summary').textContent = `${summary.site} · ${summary.nodes} nodes · ${summary.encoder_id}`;
  setCamera(summary.camera);
  mapView.set({nodes, labels: {objects: summary.objects ?? [], rooms: summary.rooms ?? []}});
  showAskable(summary.objects ?? []);
  query.rerun();
}

async function resync(topic, afterSeq) {
  if (topic === 'graph') {
    clearTimeout(graphTimer);
    graphTimer = setTimeout(loadGraph, GRAPH_RELOAD_DELAY_MS);
    return;
  }
  if (afterSeq === undefined) {
    await missions.init();
    if (missions.current) await missions.loadEvents(missions.current.id);
    return;
  }
  const pageSize = 500;
  for (let after = afterSeq; ;) {
    const {events} = await api.events(after, pageSize);
    for (const row of events) {
      stream.markSeen('events', row.seq);
      if (row.exploration_id !== undefined) {
        explorations.event({...row.payload, seq: row.seq, exploration_id: row.exploration_id});
        continue;
      }
      missions.add(eventFromRow(row));
      after = Math.max(after, row.seq);
    }
    if (events.length < pageSize) break;
  }
  missions.refreshList();
}

const stream = new Stream(['pose', 'map', 'frame', 'events', 'graph', 'exploration'], {
  onState: (state, detail) => stale.connection(state, detail),
  onResync: (topic, afterSeq) => resync(topic, afterSeq).catch((e) => stale.connection('open', e.message)),
  onMessage(topic, data, seq) {
    if (topic === 'pose') {
      stale.pose();
      mapView.addPose(data);
      const cur = missions.current;
      if (data.goal && cur && data.mission_id === cur.id) mapView.set({goal: data.goal});
    } else if (topic === 'frame') {
      camera.show(data);
    } else if (topic === 'map') {
      if (data.kind === 'probability') {
        const cur = missions.current;
        if (!cur || data.mission_id === undefined || data.mission_id === cur.id) showHeat(data);
      } else if (data.data) {
        mapView.setOccupancy(occupancyLayer(data));
      }
    } else if (topic === 'events') {
      if (data.exploration_id !== undefined) explorations.event({...data, seq});
      else missions.add({...data, seq});
    } else if (topic === 'graph') {
      // A node appears as it is inserted; the whole graph reloads once the inserts pause.
      if (data.op === 'insert' && data.pose) {
        mapView.nodes.push({id: data.id, pose: data.pose, stamp: data.stamp});
        mapView.redraw();
      }
      resync('graph');
    } else if (topic === 'exploration') {
      explorations.live(data);
    }
  },
});

$('heat-opacity').addEventListener('input', (e) => mapView.set({heatOpacity: e.target.value / 100}));
mapView.heatOpacity = $('heat-opacity').value / 100;
$('fit-map').addEventListener('click', () => mapView.fit());
drawHeatLegend($('heat-legend'));

async function main() {
  try {
    mapView.setOccupancy(occupancyLayer(await api.map()));
    await loadGraph();
  } catch (e) {
    $('graph-summary').textContent = `map or graph unavailable: ${e.message}`;
  }
  stream.connect();
  await Promise.all([missions.init(), explorations.init()]);
  document.body.dataset.ready = 'true';
}
main();
