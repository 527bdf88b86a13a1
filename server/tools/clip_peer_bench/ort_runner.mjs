// ONNX Runtime's side of server/tools/clip_peer_bench.py (not CI): one CPU session per ONNX
// file, CLIP_THREADS intra-op threads (default 1), then answers the same stdin commands as tests/bench/clip_peer_bench:
//   image|dense <chw.f32> <reps>, text <id,id,...> <reps>
// with one JSON line each (per-repetition process CPU and wall ms, the first result's values).
// Usage: node ort_runner.mjs image=<image.onnx> text=<text.onnx> dense=<dense.onnx> ...
import { readFileSync } from 'node:fs';
import { createInterface } from 'node:readline';
import { performance } from 'node:perf_hooks';
import ort from 'onnxruntime-node';

const resolution = Number(process.env.CLIP_RESOLUTION ?? 224);
const options = {
  executionProviders: ['cpu'],
  intraOpNumThreads: Number(process.env.CLIP_THREADS ?? 1),
  interOpNumThreads: 1,
  graphOptimizationLevel: 'all',
};

const cpuMs = () => {
  const u = process.cpuUsage();
  return (u.user + u.system) / 1e3;
};

const sessions = {};
const t0 = performance.now();
const c0 = cpuMs();
for (const arg of process.argv.slice(2)) {
  const [kind, path] = arg.split('=');
  sessions[kind] = await ort.InferenceSession.create(path, options);
}
const loadWall = (performance.now() - t0) / 1e3;
const loadCpu = (cpuMs() - c0) / 1e3;
console.log(JSON.stringify({
  load_wall_s: loadWall, load_cpu_s: loadCpu, rss_kib: Math.round(process.memoryUsage().rss / 1024),
}));

function inputFor(kind, argument) {
  if (kind === 'text') {
    const ids = argument.split(',').map((s) => BigInt(s));
    return new ort.Tensor('int64', BigInt64Array.from(ids), [1, ids.length]);
  }
  const bytes = readFileSync(argument);
  const values = new Float32Array(bytes.buffer, bytes.byteOffset, bytes.byteLength / 4);
  return new ort.Tensor('float32', Float32Array.from(values), [1, 3, resolution, resolution]);
}

const lines = createInterface({ input: process.stdin });
for await (const line of lines) {
  const [kind, argument, repsText] = line.trim().split(/\s+/);
  if (!kind) continue;
  const session = sessions[kind];
  if (!session) {
    console.log(JSON.stringify({ error: `no session for ${kind}` }));
    continue;
  }
  const feeds = { [session.inputNames[0]]: inputFor(kind, argument) };
  const cpu = [];
  const wall = [];
  let first = null;
  for (let r = 0; r < Number(repsText ?? 1); ++r) {
    const w = performance.now();
    const c = cpuMs();
    const out = await session.run(feeds);
    cpu.push(cpuMs() - c);
    wall.push(performance.now() - w);
    if (first === null) first = Array.from(out[session.outputNames[0]].data);
  }
  console.log(JSON.stringify({ cpu_ms: cpu, wall_ms: wall, values: first }));
}
