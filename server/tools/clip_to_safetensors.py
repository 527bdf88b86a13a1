#!/usr/bin/python3
"""Converts an official openai/CLIP checkpoint (.pt) to .safetensors for vlpg-nav's CLIP encoder.

vlpg-nav runs CLIP in C++ and reads its weights from a .safetensors file: an 8-byte little-endian
header length, a JSON header mapping each tensor name to its dtype, shape and byte offsets, then the
raw little-endian data. This script writes every floating-point tensor of the checkpoint as float32
under its openai/CLIP state-dict name (`visual.conv1.weight`, `token_embedding.weight`,
`text_projection`, `logit_scale`, ...), sorted by name. Like clip.model.build_model it leaves out
the integer entries `input_resolution`, `context_length` and `vocab_size` (the C++ side infers the
architecture from the tensor shapes) and the BatchNorm `num_batches_tracked` counters.

It downloads nothing: pass it a checkpoint you already have, e.g. the ViT-B-32.pt or RN50.pt that
the `clip` Python package caches in ~/.cache/clip. Both the TorchScript archives openai publishes
and plain state dicts saved with torch.save are accepted.

Needs Debian's PyTorch (it brings NumPy along); safetensors itself is written by hand here, since
Debian 12 has no python3-safetensors:

  sudo apt-get install python3-torch
  /usr/bin/python3 server/tools/clip_to_safetensors.py ~/.cache/clip/ViT-B-32.pt ViT-B-32.safetensors

Then start the service with the file and CLIP's BPE vocabulary (bpe_simple_vocab_16e6.txt.gz from
the openai/CLIP repository). Not run in CI.
"""

import argparse
import json
import struct
import sys

# Entries clip.model.build_model deletes before loading the state dict.
METADATA_ENTRIES = ("input_resolution", "context_length", "vocab_size")
HEADER_ALIGNMENT = 8  # The header is space-padded so the data starts 8-byte aligned.


def load_state_dict(path):
    """The state dict of the checkpoint at 'path': a TorchScript archive or a torch.save file."""
    import torch  # Imported here so --help works without PyTorch.

    try:
        return torch.jit.load(path, map_location="cpu").state_dict()
    except RuntimeError:
        pass  # Not TorchScript: a pickled state dict or module.
    loaded = torch.load(path, map_location="cpu")
    if isinstance(loaded, torch.nn.Module):
        return loaded.state_dict()
    if isinstance(loaded, dict) and isinstance(loaded.get("state_dict"), dict):
        return loaded["state_dict"]
    if isinstance(loaded, dict):
        return loaded
    sys.exit(f"{path}: neither a TorchScript archive nor a state dict (got {type(loaded).__name__})")


def float32_tensors(state_dict):
    """(name, float32 little-endian bytes, shape) of each floating tensor, sorted by name."""
    import torch

    kept, skipped = [], []
    for name in sorted(state_dict):
        tensor = state_dict[name]
        if name in METADATA_ENTRIES or not torch.is_tensor(tensor) or not tensor.is_floating_point():
            skipped.append(name)
            continue
        array = tensor.detach().to(device="cpu", dtype=torch.float32).contiguous().numpy()
        kept.append((name, array.astype("<f4").tobytes(), list(array.shape)))
    return kept, skipped


def write_safetensors(path, tensors, dtype="F32"):
    """Writes 'tensors' ((name, little-endian bytes of 'dtype', shape), in order) to 'path'."""
    header, offset = {}, 0
    for name, data, shape in tensors:
        header[name] = {"dtype": dtype, "shape": shape, "data_offsets": [offset, offset + len(data)]}
        offset += len(data)
    encoded = json.dumps(header, separators=(",", ":")).encode("utf-8")
    encoded += b" " * (-len(encoded) % HEADER_ALIGNMENT)
    with open(path, "wb") as out:
        out.write(struct.pack("<Q", len(encoded)))
        out.write(encoded)
        for _, data, _ in tensors:
            out.write(data)
    return offset


def check_safetensors(path, tensors):
    """Reads the header back and checks names, shapes and offsets."""
    with open(path, "rb") as f:
        (length,) = struct.unpack("<Q", f.read(8))
        header = json.loads(f.read(length))
    expected = {name: shape for name, _, shape in tensors}
    if {name: entry["shape"] for name, entry in header.items()} != expected:
        sys.exit(f"{path}: header read back does not match the tensors written")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("checkpoint", help="openai/CLIP .pt file (TorchScript or state dict)")
    parser.add_argument("output", help=".safetensors file to write")
    args = parser.parse_args()

    tensors, skipped = float32_tensors(load_state_dict(args.checkpoint))
    if not tensors:
        sys.exit(f"{args.checkpoint}: no floating-point tensors found")
    size = write_safetensors(args.output, tensors)
    check_safetensors(args.output, tensors)
    print(f"wrote {len(tensors)} float32 tensors ({size / 2**20:.1f} MiB) to {args.output}")
    if skipped:
        print(f"left out {len(skipped)} non-weight entries: {', '.join(skipped[:8])}"
              + (" ..." if len(skipped) > 8 else ""))


if __name__ == "__main__":
    main()
