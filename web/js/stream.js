// The dashboard stream (WebSocket /api/v1/stream): subscribes to topics, reconnects with
// backoff, and reports gaps in the sequenced topics so the caller can resync from REST by seq.

const SEQUENCED = new Set(['events', 'graph']);
const CLOSE_TOO_FAR_BEHIND = 4008;

export class Stream {
  // 'handlers': onMessage(topic, data, seq), onState(state, detail), and onResync(topic,
  // afterSeq) - called for each sequenced topic after a reconnect, and when a seq gap shows
  // that messages after 'afterSeq' (undefined: none seen yet) were missed.
  constructor(topics, handlers) {
    this.topics = topics;
    this.handlers = handlers;
    this.lastSeq = {};  // topic -> last seq seen (stream or REST).
    this.delayMs = 500;
    this.connectedOnce = false;
    this.ws = null;
    this.timer = null;
  }

  url() {
    const scheme = location.protocol === 'https:' ? 'wss:' : 'ws:';
    return `${scheme}//${location.host}/api/v1/stream`;
  }

  connect() {
    clearTimeout(this.timer);
    this.handlers.onState(this.connectedOnce ? 'reconnecting' : 'connecting');
    const ws = new WebSocket(this.url());
    this.ws = ws;
    ws.onopen = () => {
      this.delayMs = 500;
      ws.send(JSON.stringify({subscribe: this.topics}));
      this.handlers.onState('open');
      if (this.connectedOnce) {
        for (const topic of this.topics) {
          if (SEQUENCED.has(topic)) this.handlers.onResync(topic, this.lastSeq[topic]);
        }
      }
      this.connectedOnce = true;
    };
    ws.onmessage = (e) => this.receive(e.data);
    ws.onclose = (e) => {
      if (this.ws !== ws) return;
      this.ws = null;
      const wait = e.code === CLOSE_TOO_FAR_BEHIND ? 0 : this.delayMs;
      this.delayMs = Math.min(this.delayMs * 2, 10000);
      this.handlers.onState('reconnecting', `closed (${e.code}); retry in ${(wait / 1000).toFixed(1)} s`);
      this.timer = setTimeout(() => this.connect(), wait);
    };
  }

  receive(text) {
    let msg;
    try {
      msg = JSON.parse(text);
    } catch {
      return;
    }
    if (msg.type === 'error') {
      this.handlers.onState('open', `stream error: ${msg.error && msg.error.message}`);
      return;
    }
    if (!msg.topic) return;  // e.g. {"type":"subscribed"}.
    if (SEQUENCED.has(msg.topic) && Number.isInteger(msg.seq)) {
      const last = this.lastSeq[msg.topic];
      if (last !== undefined && msg.seq <= last) return;  // Already seen (REST resync).
      this.lastSeq[msg.topic] = msg.seq;
      if (last !== undefined && msg.seq > last + 1) this.handlers.onResync(msg.topic, last);
    }
    this.handlers.onMessage(msg.topic, msg.data, msg.seq);
  }

  // Records that 'seq' of 'topic' was applied from REST, so the stream's copy is skipped.
  markSeen(topic, seq) {
    if (this.lastSeq[topic] === undefined || seq > this.lastSeq[topic]) this.lastSeq[topic] = seq;
  }
}
