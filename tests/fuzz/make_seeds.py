#!/usr/bin/env python3
"""Writes the text and safetensors seed corpora of tests/fuzz/corpus (docs/fuzzing.md).

Run from the repository root: python3 tests/fuzz/make_seeds.py. Standard library only. The
jpeg_decode seeds are small cv::imencode outputs (JPEG baseline, grey, progressive, PNG) and are
kept as they are; the inputs libFuzzer found are kept too (files named after what they found).
"""
import base64
import json
import os
import struct

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")


def write(target, name, content):
    folder = os.path.join(ROOT, target)
    os.makedirs(folder, exist_ok=True)
    data = content.encode() if isinstance(content, str) else content
    with open(os.path.join(folder, name), "wb") as f:
        f.write(data)


def compact(value):
    return json.dumps(value, separators=(",", ":"), ensure_ascii=False)


def stamp(sec=12, nanosec=500000000):
    return {"stamp": {"sec": sec, "nanosec": nanosec}, "frame_id": "map"}


def ros_pose(x=1.0, y=2.0, qz=0.0, qw=1.0):
    return {"position": {"x": x, "y": y, "z": 0.0},
            "orientation": {"x": 0.0, "y": 0.0, "z": qz, "w": qw}}


def small_map(width=4, height=3):
    cells = bytes([0, 100, 255, 50] * (width * height // 4 + 1))[: width * height]
    return {"width": width, "height": height, "resolution": 0.05,
            "origin": {"x": -0.6, "y": -0.6, "theta": 0.0}, "encoding": "base64-int8",
            "data": base64.b64encode(cells).decode()}


def base64_seeds():
    for i, text in enumerate(["", "QQ==", "QUI=", "QUJD", "AGT/MgBk/zI=", "////", "not base64"]):
        write("base64", f"seed_{i}.txt", text)


def json_body_seeds():
    seeds = {
        "node": {"pose": {"x": 1.5, "y": -2.0, "theta": 0.25},
                 "embedding": [0.1, -0.2, 0.3, 0.4], "stamp": 12.5},
        "mission": {"text": "view the stove"},
        "poses": {"poses": [{"id": 3, "pose": {"x": 0, "y": 0, "theta": 3.14}}]},
        "numbers": {"a": 1e308, "b": -0.0, "c": 9223372036854775807, "d": 18446744073709551615,
                    "e": 1.5e-320, "f": [1, 2, 3, 4], "g": "\u00e9\u65e5"},
        "nested": {"pose": {"x": {"y": [[], {}]}, "theta": None}, "embedding": None},
    }
    for name, value in seeds.items():
        write("json_body", name + ".json", compact(value))
    write("json_body", "not_object.json", "[1, 2, 3]")
    write("json_body", "truncated.json", '{"pose": {"x": 1, "y"')


def router_seeds():
    lines = [
        "GET /api/v1/missions/12",
        "GET /api/v1/missions?state=accepted&limit=10&before=99",
        "GET /api/v1/missions/%ff/events",
        "POST /api/v1/missions/3/cancel\nBearer fuzz-token",
        "DELETE /api/v1/graph/nodes/5\nBearer wrong",
        "GET /api/v1/graph/nodes?limit=%31%30&limit=2",
        "PUT /api/v1/graph/nodes/7",
        "GET /",
        "GET /js/app.js?v=3",
        "GET /%2e%2e/secret.txt",
        "GET /escape.txt",
        "POST /index.html",
        "GET /api",
        "GET /healthz",
    ]
    for i, line in enumerate(lines):
        write("router", f"seed_{i:02d}.txt", line)


def foxglove_seeds():
    seeds = [
        {"op": "subscribe", "subscriptions": [{"id": 1, "channelId": 3}, {"id": 2, "channelId": 4}]},
        {"op": "unsubscribe", "subscriptionIds": [1, 2]},
        {"op": "advertise", "channels": [{"id": 7, "topic": "/cmd_vel", "encoding": "json",
                                          "schemaName": "geometry_msgs/Twist"}]},
        {"op": "unadvertise", "channelIds": [7]},
        {"op": "subscribe", "subscriptions": [{"id": 4294967295, "channelId": -1}]},
        {"op": "getParameters", "parameterNames": []},
    ]
    for i, value in enumerate(seeds):
        write("foxglove_protocol", f"text_{i}.json", compact(value))
    write("foxglove_protocol", "binary_0.bin", b"\x01\x07\x00\x00\x00{\"linear\":{}}")
    write("foxglove_protocol", "binary_short.bin", b"\x01\x07\x00")


def robot_seeds():
    seeds = {
        "hello": {"op": "hello", "name": "sim", "protocol": 1,
                  "capabilities": ["cmd_vel", "goal_pose"]},
        "odometry": {"op": "odometry", "header": stamp(), "child_frame_id": "base_link",
                     "pose": ros_pose(0.5, 1.5, 0.3826834, 0.9238795),
                     "twist": {"linear": {"x": 0.2, "y": 0.0, "z": 0.0},
                               "angular": {"x": 0.0, "y": 0.0, "z": 0.1}},
                     "ground_truth": ros_pose(0.51, 1.49)},
        "map": {"op": "map", "header": stamp(), "map": small_map()},
        "detection": {"op": "detection", "header": stamp(), "object": "stove",
                      "camera_pose": ros_pose(),
                      "detection": {"u_min": 10, "v_min": 20, "u_max": 60, "v_max": 90,
                                    "score": 0.8, "label": "stove"}},
        "no_detection": {"op": "detection", "header": stamp(), "object": "stove",
                         "camera_pose": ros_pose(), "detection": None},
        "frame": {"op": "frame", "header": stamp(), "format": "jpeg",
                  "data": base64.b64encode(b"\xff\xd8\xff\xe0\x00\x10JFIF\x00\xff\xd9").decode()},
        "feedback": {"op": "navigate_feedback", "goal_id": 3, "distance_remaining": 2.5},
        "result": {"op": "navigate_result", "goal_id": 3, "status": "canceled"},
        "welcome": {"op": "welcome", "session": 4, "protocol": 1, "control_period": 0.1},
        "cmd_vel": {"op": "cmd_vel", "linear": {"x": 0.3, "y": 0, "z": 0},
                    "angular": {"x": 0, "y": 0, "z": -0.5}},
        "navigate": {"op": "navigate_to_pose", "goal_id": 9,
                     "pose": {"header": stamp(0, 0), "pose": ros_pose(3.0, -1.0, 1.0, 0.0)}},
        "cancel": {"op": "cancel_goal", "goal_id": 9},
        "stop": {"op": "stop"},
        "detect": {"op": "detect", "object": "bedside lamp"},
        "error": {"op": "error", "error": {"code": "invalid_value", "message": "bad",
                                           "field": "pose.x"}},
    }
    for name, value in seeds.items():
        write("robot_protocol", name + ".json", compact(value))


def map_json_seeds():
    write("map_json", "map_4x3.json", compact(small_map()))
    write("map_json", "map_1x1.json", compact(small_map(1, 1)))
    bad = small_map()
    bad["resolution"] = 5e-324
    write("map_json", "tiny_resolution.json", compact(bad))


PGM_SEPARATOR = "\n--- pgm ---\n"


def map_server_seeds():
    yaml = ("image: map.pgm\nmode: {mode}\nresolution: 0.05\norigin: [-0.6, -0.6, 0]\n"
            "negate: {negate}\noccupied_thresh: 0.65\nfree_thresh: 0.196  # comment\n")
    pixels = bytes([0, 254, 205, 100, 254, 254, 0, 205, 30, 220, 254, 0])
    p5 = b"P5\n# CREATOR: seed\n4 3\n255\n" + pixels
    p2 = ("P2\n4 3\n255\n" + " ".join(str(p) for p in pixels) + "\n").encode()
    raw = b"P5 4 3 255 " + bytes([0, 100, 255, 50] * 3)
    for name, mode, negate, pgm in [("trinary_p5", "trinary", 0, p5), ("scale_p2", "scale", 1, p2),
                                    ("raw_p5", "raw", 0, raw)]:
        write("map_server", name + ".txt",
              yaml.format(mode=mode, negate=negate).encode() + PGM_SEPARATOR.encode() + pgm)
    write("map_server", "aws_yaml_only.txt",
          "image: 'map.pgm'\nresolution: 0.050000\norigin: [-12.500000, -12.500000, 0.000000]\n"
          "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")


def world_seeds(repo):
    worlds = os.path.join(repo, "server", "worlds", "two_bedroom_house")
    with open(os.path.join(worlds, "objects.json")) as f:
        objects = json.load(f)
    objects["objects"] = objects["objects"][:3]
    write("world_objects", "two_bedroom_3_objects.json", json.dumps(objects, indent=1))
    write("world_objects", "minimal.json", compact({"objects": [{
        "name": "stove_1", "category": "stove", "aliases": ["range"], "structural": False,
        "pose": {"x": 1, "y": 2, "yaw": 0.5},
        "footprint": [[0, 0], [1, 0], [1, 1], [0, 1]], "z_min": 0, "z_max": 0.9}]}))
    with open(os.path.join(worlds, "house.json")) as f:
        house = json.load(f)
    house["description"] = "seed: the first walls and rooms of two_bedroom_house"
    house["walls"] = house["walls"][:4]
    house["rooms"] = [dict(r, objects=r["objects"][:3]) for r in house["rooms"][:2]]
    write("world_spec", "two_bedroom_part.json", json.dumps(house, indent=1))
    write("world_spec", "minimal.json", compact({
        "name": "box", "walls": [{"from": [0, 0], "to": [4, 0]}],
        "rooms": [{"room": "hall", "objects": [
            {"category": "bar stool", "pose": {"x": 1, "y": 1, "yaw_deg": 90},
             "size": [0.4, 0.4], "z_min": 0, "z_max": 0.8},
            {"category": "bar stool", "pose": {"x": 2, "y": 1, "yaw_deg": -720},
             "size": [0.4, 0.4], "z_min": 0, "z_max": 0.8}]}]}))


def safetensors_file(tensors, metadata=None):
    header, data = {}, b""
    if metadata is not None:
        header["__metadata__"] = metadata
    for name, (dtype, shape, payload) in tensors.items():
        header[name] = {"dtype": dtype, "shape": shape,
                        "data_offsets": [len(data), len(data) + len(payload)]}
        data += payload
    text = compact(header).encode()
    text += b" " * (-len(text) % 8)
    return struct.pack("<Q", len(text)) + text + data


def safetensors_seeds():
    f32 = struct.pack("<6f", 1.0, -2.0, 0.5, 3.25, -0.0, 1e-3)
    f16 = struct.pack("<4H", 0x3C00, 0xC000, 0x7BFF, 0x0001)  # 1, -2, 65504, subnormal
    bf16 = struct.pack("<2H", 0x3F80, 0xFF80)  # 1, -inf
    write("safetensors", "f32_2x3.safetensors",
          safetensors_file({"weight": ("F32", [2, 3], f32)}, {"format": "pt"}))
    write("safetensors", "mixed.safetensors",
          safetensors_file({"a": ("F16", [4], f16), "b": ("BF16", [1, 2], bf16),
                            "scalar": ("F32", [], struct.pack("<f", 7.0))}))
    write("safetensors", "empty_tensor.safetensors",
          safetensors_file({"e": ("F32", [0, 3], b"")}, {"nested": {"a": [1, {"b": None}]}}))


def clip_tokenizer_seeds(shared):
    with open(os.path.join(shared, "clip", "tokenizer_vectors.json")) as f:
        cases = json.load(f)["cases"]
    for i, case in enumerate(cases[:30]):
        write("clip_tokenizer", f"case_{i:02d}.txt", case["text"][:200])
    write("clip_tokenizer", "html.txt", "&amp;lt;b&amp;gt; caf&eacute; &#x1F600; &#128512; &notanentity;")
    write("clip_tokenizer", "invalid_utf8.txt", b"view \xff\xfe the \xc3\x28 stove \xed\xa0\x80")


def main():
    repo = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    shared = os.path.join(repo, "..", "shared")
    base64_seeds()
    json_body_seeds()
    router_seeds()
    foxglove_seeds()
    robot_seeds()
    map_json_seeds()
    map_server_seeds()
    world_seeds(repo)
    safetensors_seeds()
    clip_tokenizer_seeds(shared)


if __name__ == "__main__":
    main()
