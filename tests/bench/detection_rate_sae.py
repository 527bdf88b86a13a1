#!/usr/bin/python3
"""Missions' SAE with the service's detector limited to a rate (docs/robot_link.md).

`vlpg-nav serve --robot remote --perception clip --detection-rate-hz R` drives
`vlpg-nav sim-robot --pixels-only --known-map` on loopback, for each rate, start and object, on a
graph explored once with `vlpg-nav explore --perception clip`. Prints one row per mission and a
table per rate (success rate, mean SAE with failures as 0, mean robot time).

usage: detection_rate_sae.py BUILD_DIR OUT_DIR [--rates 0,10,5,2] [--objects "coffee table"]
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import time
import urllib.error
import urllib.request

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
WORLD = os.path.join(SOURCE, "server/worlds/two_bedroom_house")
# Hallway poses (x, y, theta): the house's hallway runs east-west at y 5.5-6.9.
STARTS = ["1.5,6.2,0", "8.0,6.2,3.14", "4.5,6.2,1.57"][
    : int(os.environ.get("VLPG_BENCH_STARTS", "3"))]


def request(port, method, path, body=None):
    data = None if body is None else json.dumps(body).encode()
    req = urllib.request.Request(f"http://127.0.0.1:{port}{path}", data=data, method=method,
                                 headers={"Content-Type": "application/json"})
    with urllib.request.urlopen(req, timeout=10) as r:
        return json.loads(r.read() or b"{}")


def start_server(cli, db, rate_hz, log):
    p = subprocess.Popen([cli, "serve", "--port", "0", "--db", db, "--world", WORLD,
                          "--robot", "remote", "--perception", "clip",
                          "--detection-rate-hz", str(rate_hz)],
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    for line in p.stderr:
        log.write(line)
        j = json.loads(line)
        if j.get("msg") == "listening":
            return p, j["port"]
    raise RuntimeError("serve did not start")


def mission(cli, db, rate_hz, start, text, robot_rate, out):
    with open(os.path.join(out, "serve.log"), "a") as log:
        server, port = start_server(cli, db, rate_hz, log)
    robot = subprocess.Popen([cli, "sim-robot", "--connect", f"ws://127.0.0.1:{port}/api/v1/robot",
                              "--world", WORLD, "--rate", str(robot_rate), "--start", start,
                              "--pixels-only", "--known-map"],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.time() + 60
        while True:  # 409 robot_unavailable until the robot's first odometry.
            try:
                m = request(port, "POST", "/api/v1/missions", {"text": text})
                break
            except urllib.error.HTTPError as e:
                if e.code != 409 or time.time() > deadline:
                    raise
                time.sleep(0.2)
        while True:
            m = request(port, "GET", f"/api/v1/missions/{m['id']}")
            if m["state"] in ("succeeded", "aborted", "canceled"):
                break
            time.sleep(0.5)
        metrics = urllib.request.urlopen(f"http://127.0.0.1:{port}/metrics").read().decode()
        detect_s = next((float(l.split()[1]) for l in metrics.splitlines()
                         if l.startswith("vlpg_detection_seconds ")), float("nan"))
        return m, detect_s
    finally:
        robot.terminate()
        robot.wait()
        server.terminate()
        server.wait()


def main():
    a = argparse.ArgumentParser()
    a.add_argument("build")
    a.add_argument("out")
    a.add_argument("--rates", default="0,10,5,2")
    a.add_argument("--objects", default="coffee table")
    a.add_argument("--robot-rate", type=float, default=1.0)
    args = a.parse_args()
    cli = os.path.join(args.build, "server", "vlpg-nav")
    os.makedirs(args.out, exist_ok=True)
    graph = os.path.join(args.out, "graph.sqlite")
    if not os.path.exists(graph):
        subprocess.run([cli, "explore", "--world", WORLD, "--db", graph, "--perception", "clip",
                        "--max-time", "60"], check=True, stderr=subprocess.DEVNULL)
    rows = []
    for rate in [float(r) for r in args.rates.split(",")]:
        for obj in args.objects.split(","):
            for start in STARTS:
                db = os.path.join(args.out, "run.sqlite")
                shutil.copyfile(graph, db)
                m, detect_s = mission(cli, db, rate, start, f"view the {obj}", args.robot_rate,
                                      args.out)
                r = m.get("result") or {}
                rows.append((rate, obj, start, m["state"], r.get("sae") or 0.0,
                             r.get("duration_s"), r.get("replans"), detect_s,
                             bool(r.get("in_view"))))
                print(*rows[-1], sep="\t", flush=True)
    # "succeeded" is the mission's verdict; "in view" the simulator's truth at its end pose.
    print("\n| detection_rate_hz | missions | succeeded | in view | mean SAE | mean robot time, s |")
    print("|---|---|---|---|---|---|")
    for rate in sorted({r[0] for r in rows}):
        sel = [r for r in rows if r[0] == rate]
        ok = sum(r[3] == "succeeded" for r in sel)
        seen = sum(r[8] for r in sel)
        sae = sum(r[4] for r in sel) / len(sel)
        t = sum(r[5] or 0.0 for r in sel) / len(sel)
        print(f"| {rate:g} | {len(sel)} | {ok} | {seen} | {sae:.3f} | {t:.1f} |")


if __name__ == "__main__":
    sys.exit(main())
