// ONNX Runtime's time per graph node for one CLIP ONNX file (not CI): the per-layer side of
// docs/clip_performance.md's breakdown, to set beside clip_bench's BM_ResNetStages. Runs the
// session (the same options as ort_runner.mjs) on a zero image 'warmup' times, then 'runs'
// times with ORT's profiler on, and prints one JSON line per node (name, op, output shape,
// median microseconds per run) and one per stage (the node names' /visual/<stage>/ part).
// Usage: node ort_profile.mjs <image.onnx> [runs=20] [warmup=5]
// Pin it like the peer benchmark: taskset -c 1 node ort_profile.mjs /tmp/clip_peer/rn50_image.onnx
import { mkdtempSync, readdirSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import ort from 'onnxruntime-node';

const [path, runsText = '20', warmupText = '5'] = process.argv.slice(2);
if (!path) {
  console.error('usage: node ort_profile.mjs <image.onnx> [runs] [warmup]');
  process.exit(2);
}
const runs = Number(runsText);
const resolution = Number(process.env.CLIP_RESOLUTION ?? 224);
const directory = mkdtempSync(join(tmpdir(), 'ort_profile_'));
const session = await ort.InferenceSession.create(path, {
  executionProviders: ['cpu'],
  intraOpNumThreads: Number(process.env.CLIP_THREADS ?? 1),
  interOpNumThreads: 1,
  graphOptimizationLevel: 'all',
  enableProfiling: true,
  profileFilePrefix: join(directory, 'ort'),
});
const pixels = new Float32Array(3 * resolution * resolution);
const feeds = { [session.inputNames[0]]: new ort.Tensor('float32', pixels, [1, 3, resolution, resolution]) };
for (let i = 0; i < Number(warmupText) + runs; ++i) await session.run(feeds);
session.endProfiling();

const file = readdirSync(directory).find((name) => name.endsWith('.json'));
const events = JSON.parse(readFileSync(join(directory, file), 'utf8'));
rmSync(directory, { recursive: true });

const median = (values) => {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.floor(sorted.length / 2)];
};
// Node events of the last 'runs' runs (the warm-up runs come first in the file).
const nodes = new Map();
for (const event of events) {
  if (event.cat !== 'Node' || !event.name.endsWith('_kernel_time')) continue;
  const name = event.name.slice(0, -'_kernel_time'.length);
  if (!nodes.has(name)) nodes.set(name, { op: event.args.op_name, shape: event.args.output_type_shape, us: [] });
  nodes.get(name).us.push(event.dur);
}
const stages = new Map();
let total = 0;
for (const [name, node] of nodes) {
  const us = median(node.us.slice(-runs));
  total += us;
  const stage = (name.match(/\/visual\/(layer\d|attnpool)/) ?? [null, 'stem'])[1];
  stages.set(stage, (stages.get(stage) ?? 0) + us);
  console.log(JSON.stringify({ node: name, op: node.op, shape: node.shape, us }));
}
for (const [stage, us] of stages) console.log(JSON.stringify({ stage, ms: us / 1e3 }));
console.log(JSON.stringify({ total_ms: total / 1e3, runs }));
