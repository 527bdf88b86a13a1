#!/usr/bin/python3
"""CLIP speed, load time and memory: vlpg-nav against ONNX Runtime and PyTorch (not run in CI).

Builds openai/CLIP-shaped models with seeded random weights (clip_reference_model.py: ViT-B/32,
RN50 and the simulator's small ViT), converts each with clip_to_safetensors.py, exports ONNX, and
times, on one thread pinned to one core (run the script under `taskset -c N`; the runners
inherit it) or with --threads 2 on two (`taskset -c 0,1`), interleaved round by round:
  ours   tests/bench/clip_peer_bench (the portable build's ClipEncoder, kernels chosen at run time)
  ORT    onnxruntime-node via clip_peer_bench/ort_runner.mjs (intra-op threads = --threads)
  torch  this process, torch.set_num_threads(--threads)
Rows: image towers, the text tower at 77 positions and at a 7-token prompt, MaskCLIP dense
features. It checks that all three agree (max abs difference of the unit vectors) and prints
medians of the per-run process CPU time and wall time, and the ratios, as a Markdown table; then load
time and memory. Nothing downloads. Setup (docs/clip_performance.md):

  apt-get install python3-torch python3-onnx
  (cd server/tools/clip_peer_bench && ONNXRUNTIME_NODE_INSTALL=skip npm ci)
  cmake --build build --target clip_peer_bench
  taskset -c 1 /usr/bin/python3 server/tools/clip_peer_bench.py --build build --work /tmp/clip_peer
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import torch

sys.path.insert(0, str(Path(__file__).resolve().parent))
import clip_reference_model as ref  # noqa: E402

TOOLS = Path(__file__).resolve().parent
VOCAB = "../shared/clip/bpe_simple_vocab_16e6.txt.gz"
# "a photo of a stove." as CLIP tokenizes it, zero-padded to 77 (the end token is the largest id).
SHORT_PROMPT = [49406, 320, 1125, 539, 320, 19262, 269, 49407]
AGREEMENT = 1e-4  # Max abs difference of unit vectors (or of dense rows) that counts as agreeing.


class Runner:
    """A runner process answering one JSON line per stdin command."""

    def __init__(self, argv, env=None):
        self.process = subprocess.Popen(argv, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                        text=True, env={**os.environ, **(env or {})})
        self.hello = self._read()

    def _read(self):
        line = self.process.stdout.readline()
        if not line:
            sys.exit(f"runner {self.process.args[0]} ended early")
        return json.loads(line)

    def run(self, kind, argument, reps):
        self.process.stdin.write(f"{kind} {argument} {reps}\n")
        self.process.stdin.flush()
        answer = self._read()
        if "error" in answer:
            sys.exit(f"{self.process.args[0]}: {answer['error']}")
        return answer

    def close(self):
        self.process.stdin.close()
        self.process.wait()


def export_models(name, work):
    """The model's .safetensors (through clip_to_safetensors.py) and ONNX files."""
    torch.manual_seed(0)
    model = ref.randomize(ref.build(name), seed=1)
    checkpoint = work / f"{name}.pt"
    weights = work / f"{name}.safetensors"
    if not weights.exists():
        torch.save(model.state_dict(), checkpoint)
        subprocess.run([sys.executable, str(TOOLS / "clip_to_safetensors.py"), str(checkpoint),
                        str(weights)], check=True, stdout=subprocess.DEVNULL)
        checkpoint.unlink()
    side = ref.SHAPES[name]["image_resolution"]
    image = torch.zeros(1, 3, side, side)
    tokens = torch.tensor([SHORT_PROMPT + [0] * (77 - len(SHORT_PROMPT))])
    model.requires_grad_(False)
    wrappers = {"image": image, "dense": image, "text": tokens}
    onnx = {}
    for kind, example in wrappers.items():
        onnx[kind] = work / f"{name}_{kind}.onnx"
        if not onnx[kind].exists():
            # eval(): export restores the wrapper's mode, and a training-mode wrapper would put
            # the model's BatchNorm into training mode for the timings after it.
            torch.onnx.export(Entry(model, kind).eval(), (example,), str(onnx[kind]), opset_version=14,
                              input_names=["input"], output_names=["output"])
    return model, weights, onnx


class Entry(torch.nn.Module):
    """One entry point of the model as a module of its own, for torch.onnx.export."""

    def __init__(self, model, kind):
        super().__init__()
        self.model = model
        self.kind = kind

    def forward(self, x):
        if self.kind == "image":
            return self.model.encode_image(x)
        if self.kind == "dense":
            return self.model.visual.dense_features(x)
        return self.model.encode_text(x)


def unit_rows(values, width):
    rows = np.asarray(values, dtype=np.float64).reshape(-1, width)
    return rows / np.linalg.norm(rows, axis=1, keepdims=True)


def time_torch(fn, argument, reps):
    cpu, wall, first = [], [], None
    with torch.no_grad():
        for _ in range(reps):
            c, w = time.process_time(), time.perf_counter()
            out = fn(argument)
            cpu.append((time.process_time() - c) * 1e3)
            wall.append((time.perf_counter() - w) * 1e3)
            if first is None:
                first = out.reshape(-1).tolist()
    return {"cpu_ms": cpu, "wall_ms": wall, "values": first}


def measure_row(label, kind, model, runners, argument, torch_input, rounds, reps, width):
    """Interleaved rounds of the three runners; medians, ratios and agreement."""
    samples = {name: {"cpu": [], "wall": []} for name in ("ours", "ort", "torch")}
    values = {}
    fn = {"image": model.encode_image, "dense": model.visual.dense_features,
          "text": model.encode_text}[kind]
    order = ["ours", "ort", "torch"]
    for r in range(rounds):
        for name in order[r % 3:] + order[:r % 3]:  # Rotate who runs first.
            if name == "torch":
                answer = time_torch(fn, torch_input, reps)
            else:
                answer = runners[name].run(kind, argument, reps)
            samples[name]["cpu"] += answer["cpu_ms"]
            samples[name]["wall"] += answer["wall_ms"]
            values[name] = unit_rows(answer["values"], width)
    diff = {n: float(np.abs(values[n] - values["torch"]).max()) for n in ("ours", "ort")}
    med = {n: {k: statistics.median(v) for k, v in s.items()} for n, s in samples.items()}
    return {"row": label, "median": med, "diff_vs_torch": diff,
            "agree": all(d <= AGREEMENT for d in diff.values()), "runs": rounds * reps}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build", default="build", help="CMake build tree with clip_peer_bench")
    parser.add_argument("--work", default="/tmp/clip_peer_bench", help="models are written here")
    parser.add_argument("--models", default="vit_b32,rn50,vit_small")
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--reps", type=int, default=3)
    parser.add_argument("--threads", type=int, default=1,
                        help="threads per forward pass, for all three implementations")
    parser.add_argument("--json", help="also write the results here")
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    work = Path(args.work)
    work.mkdir(parents=True, exist_ok=True)
    ours_bin = Path(args.build) / "tests/bench/clip_peer_bench"
    results, loads = [], []
    load_at_start = os.getloadavg()[0]
    rng = np.random.default_rng(7)
    for name in args.models.split(","):
        model, weights, onnx = export_models(name, work)
        side = ref.SHAPES[name]["image_resolution"]
        embed = ref.SHAPES[name]["embed_dim"]
        image = rng.standard_normal((3, side, side)).astype("<f4")
        image_path = work / f"{name}_image.f32"
        image.tofile(image_path)
        ours = Runner([str(ours_bin), str(weights), VOCAB, str(args.threads)])
        ort = Runner(["node", str(TOOLS / "clip_peer_bench/ort_runner.mjs")] +
                     [f"{k}={v}" for k, v in onnx.items()],
                     env={"CLIP_RESOLUTION": str(side), "CLIP_THREADS": str(args.threads)})
        size_mib = weights.stat().st_size / 2 ** 20
        loads.append({"model": name, "file_mib": size_mib, "ours": ours.hello, "ort": ort.hello})
        runners = {"ours": ours, "ort": ort}
        torch_image = torch.from_numpy(image)[None]
        rows = [(f"{name} image", "image", str(image_path), torch_image, embed),
                (f"{name} MaskCLIP dense", "dense", str(image_path), torch_image, embed)]
        if name == "vit_b32":
            for label, ids in (("text, 77 positions", SHORT_PROMPT + [1] * 69),
                               ("text, 7-token prompt", SHORT_PROMPT + [0] * 69)):
                # The 77-position row fills the context with a filler id (below the end token).
                if label.startswith("text, 77"):
                    ids = SHORT_PROMPT[:-1] + [320] * 69 + [49407]
                rows.append((label, "text", ",".join(map(str, ids)), torch.tensor([ids]), embed))
        for label, kind, argument, torch_input, width in rows:
            result = measure_row(label, kind, model, runners, argument, torch_input,
                                 args.rounds, args.reps, width)
            results.append(result)
            print(json.dumps(result), file=sys.stderr, flush=True)
        ours.close()
        ort.close()
    cpu = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    model_name = next((l.split(":", 1)[1].strip() for l in cpu.splitlines()
                       if l.startswith("Model name")), "?")
    load = os.getloadavg()
    print(f"\nCPU: {model_name}; {args.threads} thread(s), pinned: "
          f"{sorted(os.sched_getaffinity(0))}; load average {load_at_start:.1f} at the start, "
          f"{load[0]:.1f} at the end; "
          f"ours' kernels: {loads[0]['ours']['simd']}; medians of {results[0]['runs']} runs\n")
    print("| row | ours ms | ORT ms | torch ms | ours/ORT | ours/torch | ours/ORT wall "
          "| agree (max diff) |")
    print("|---|---:|---:|---:|---:|---:|---:|---|")
    for r in results:
        m = r["median"]
        print(f"| {r['row']} | {m['ours']['cpu']:.1f} | {m['ort']['cpu']:.1f} | "
              f"{m['torch']['cpu']:.1f} | {m['ours']['cpu'] / m['ort']['cpu']:.2f} | "
              f"{m['ours']['cpu'] / m['torch']['cpu']:.2f} | "
              f"{m['ours']['wall'] / m['ort']['wall']:.2f} | "
              f"{'yes' if r['agree'] else 'NO'} ({max(r['diff_vs_torch'].values()):.1e}) |")
    print("\n(ms: process CPU time, all threads; wall-clock medians in --json.)\n")
    print("| model | file MiB | ours load s | ORT load s | ours VmHWM MiB | ours VmRSS MiB "
          "| ORT RSS MiB |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for l in loads:
        o, t = l["ours"], l["ort"]
        print(f"| {l['model']} | {l['file_mib']:.0f} | {o['load_wall_s']:.2f} | "
              f"{t['load_wall_s']:.2f} | {o['vm_hwm_kib'] / 1024:.0f} | "
              f"{o['vm_rss_kib'] / 1024:.0f} | {t['rss_kib'] / 1024:.0f} |")
    if args.json:
        Path(args.json).write_text(json.dumps({"cpu": model_name, "rows": results,
                                               "loads": loads}, indent=1))
    if not all(r["agree"] for r in results):
        sys.exit("the three implementations disagree (see the table)")


if __name__ == "__main__":
    main()
