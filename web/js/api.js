// The service's REST API (/api/v1, README "API"). Every call resolves to the parsed JSON body
// or rejects with an ApiError carrying the service's {"error": {code, message, field}}.

export class ApiError extends Error {
  constructor(status, code, message, field) {
    super(message);
    this.status = status;
    this.code = code;
    this.field = field ?? null;
  }
}

// A bearer token for the mutating endpoints, when the service was started with one: open the
// page as /#token=SECRET once and it is kept in this tab's session storage.
function bearerToken() {
  const m = location.hash.match(/token=([^&]+)/);
  if (m) sessionStorage.setItem('vlpg-token', decodeURIComponent(m[1]));
  return sessionStorage.getItem('vlpg-token');
}

async function request(method, path, body) {
  const headers = {Accept: 'application/json'};
  const token = bearerToken();
  if (token) headers.Authorization = `Bearer ${token}`;
  const init = {method, headers};
  if (body !== undefined) {
    headers['Content-Type'] = 'application/json';
    init.body = JSON.stringify(body);
  }
  let res;
  try {
    res = await fetch(path, init);
  } catch (e) {
    throw new ApiError(0, 'network', `the service cannot be reached (${e.message})`);
  }
  const text = await res.text();
  let json = null;
  try {
    json = text ? JSON.parse(text) : null;
  } catch {
    json = null;
  }
  if (!res.ok) {
    const err = (json && json.error) || {};
    throw new ApiError(res.status, err.code || `http_${res.status}`,
                       err.message || `HTTP ${res.status} ${res.statusText}`.trim(), err.field);
  }
  return json;
}

function query(params) {
  const q = new URLSearchParams();
  for (const [k, v] of Object.entries(params)) if (v !== undefined && v !== null) q.set(k, v);
  const s = q.toString();
  return s ? `?${s}` : '';
}

export const api = {
  graph: () => request('GET', '/api/v1/graph'),
  nodes: (offset, limit) => request('GET', `/api/v1/graph/nodes${query({offset, limit})}`),
  map: () => request('GET', '/api/v1/map'),
  robot: () => request('GET', '/api/v1/robot'),
  viewpoints: (object, k, minProbability) =>
    request('POST', '/api/v1/viewpoints', {object, k, min_probability: minProbability}),
  createMission: (text) => request('POST', '/api/v1/missions', {text}),
  mission: (id) => request('GET', `/api/v1/missions/${id}`),
  missions: ({state, limit, before} = {}) =>
    request('GET', `/api/v1/missions${query({state, limit, before})}`),
  cancelMission: (id) => request('POST', `/api/v1/missions/${id}/cancel`),
  missionEvents: (id, afterSeq) =>
    request('GET', `/api/v1/missions/${id}/events${query({after_seq: afterSeq})}`),
  events: (afterSeq, limit) => request('GET', `/api/v1/events${query({after_seq: afterSeq, limit})}`),
  probabilityMap: (id) => request('GET', `/api/v1/missions/${id}/probability_map`),
  createExploration: (bounds = {}) => request('POST', '/api/v1/explorations', bounds),
  explorations: ({state, limit, before} = {}) =>
    request('GET', `/api/v1/explorations${query({state, limit, before})}`),
  cancelExploration: (id) => request('POST', `/api/v1/explorations/${id}/cancel`),
};

// Every live node of the graph, paging through GET /api/v1/graph/nodes.
export async function allNodes(pageSize = 1000) {
  const nodes = [];
  for (let offset = 0; ; offset += pageSize) {
    const page = await api.nodes(offset, pageSize);
    nodes.push(...page.nodes);
    if (page.nodes.length < pageSize || nodes.length >= page.total) return nodes;
  }
}
