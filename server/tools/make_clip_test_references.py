#!/usr/bin/python3
"""Writes the tiny CLIP references of tests/core/perception/clip/data (run by hand, not CI).

Two small openai/CLIP-shaped models (clip_reference_model.py) with seeded weights in which every
part the C++ folds or skips when it is trivial is not: BatchNorm running means and variances far
from 0 and 1 and affine weights far from 1, LayerNorm weights and biases, attention in-projection
and output biases. Each is converted with clip_to_safetensors.py to <name>.safetensors, and
<name>_reference.json holds the config, inputs (normalised NCHW images, token ids) and PyTorch's
encode_image, encode_text, MaskCLIP dense features and logits_per_image. Small on purpose (a
512-token vocabulary, 16 positions): the files stay under a megabyte each.

  /usr/bin/python3 server/tools/make_clip_test_references.py tests/core/perception/clip/data
"""

import argparse
import json
import subprocess
import sys
from pathlib import Path

import torch

sys.path.insert(0, str(Path(__file__).resolve().parent))
import clip_reference_model as ref  # noqa: E402

TEXT = dict(context_length=16, vocab_size=512, transformer_width=32, transformer_heads=2,
            transformer_layers=2)
MODELS = {
    "tiny_vit": dict(embed_dim=32, image_resolution=32, vision_layers=2, vision_width=64,
                     vision_patch_size=8),
    "tiny_resnet": dict(embed_dim=32, image_resolution=64, vision_layers=(1, 2, 1, 1),
                        vision_width=8, vision_patch_size=None),
}
# Token ids: start, words, end (the largest id, as CLIP's end-of-text), zero padding.
TOKENS = [[510, 17, 301, 42, 511], [510, 5, 511], [510, 99, 98, 97, 96, 95, 94, 93, 92, 511]]


def rounded(tensor):
    return [round(float(v), 8) for v in tensor.reshape(-1)]


def write(name, out):
    model = ref.randomize(ref.CLIP(**MODELS[name], **TEXT), seed=3 if "vit" in name else 4)
    checkpoint = out / f"{name}.pt"
    torch.save(model.state_dict(), checkpoint)
    subprocess.run([sys.executable, str(Path(__file__).parent / "clip_to_safetensors.py"),
                    str(checkpoint), str(out / f"{name}.safetensors")], check=True)
    checkpoint.unlink()
    side = MODELS[name]["image_resolution"]
    images = torch.randn(2, 3, side, side, generator=torch.Generator().manual_seed(5))
    tokens = torch.tensor([t + [0] * (TEXT["context_length"] - len(t)) for t in TOKENS])
    with torch.no_grad():
        image_features = model.encode_image(images)
        text_features = model.encode_text(tokens)
        dense = model.visual.dense_features(images)
        logits = 100.0 * (image_features / image_features.norm(dim=-1, keepdim=True)) @ (
            text_features / text_features.norm(dim=-1, keepdim=True)).T
    scale = max(image_features.abs().max(), text_features.abs().max(), dense.abs().max())
    reference = {
        "config": {**MODELS[name], **TEXT},
        "images_nchw": [img.tolist() for img in images],
        "tokens": tokens.tolist(),
        "image_features": [rounded(f) for f in image_features],
        "text_features": [rounded(f) for f in text_features],
        "dense_features": [[rounded(row) for row in d] for d in dense],
        "logits_per_image": [[round(float(v), 6) for v in row] for row in logits],
        # float32 against float32 in another order: relative to the largest value.
        "tolerance": float(2e-5 * max(1.0, float(scale))),
    }
    (out / f"{name}_reference.json").write_text(json.dumps(reference))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("out", type=Path)
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    torch.set_num_threads(1)
    for name in MODELS:
        write(name, args.out)


if __name__ == "__main__":
    main()
