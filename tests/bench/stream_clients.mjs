// Stream load for the README's benchmark: N dashboard-like WebSocket clients subscribed to
// pose, frame, map and events for D seconds against a running vlpg-nav serve; prints totals.
//   node --experimental-websocket tests/bench/stream_clients.mjs PORT N SECONDS  (Node >= 20)
const [port, n, seconds] = process.argv.slice(2).map(Number);
let messages = 0, bytes = 0, open = 0;
const sockets = [];
for (let i = 0; i < n; i++) {
  const ws = new WebSocket(`ws://127.0.0.1:${port}/api/v1/stream`);
  ws.onopen = () => { open++; ws.send(JSON.stringify({subscribe: ['pose', 'frame', 'map', 'events']})); };
  ws.onmessage = (e) => { messages++; bytes += e.data.length; };
  sockets.push(ws);
}
setTimeout(() => {
  console.log(JSON.stringify({clients: open, messages, mbytes: bytes / 1e6, per_client_hz: messages / n / seconds}));
  sockets.forEach((s) => s.close());
  process.exit(0);
}, seconds * 1000);
