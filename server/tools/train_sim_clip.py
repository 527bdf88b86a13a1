#!/usr/bin/python3
"""Trains a small CLIP on frames of vlpg-nav's simulator (docs/sim_clip_model.md).

The model is openai/CLIP's architecture at small widths (a ViT image tower, the text tower with
CLIP's BPE tokenizer and context 77) under openai/CLIP's state-dict names, written as float16
.safetensors, so vlpg-nav's C++ ClipEncoder and ClipDetector load it unchanged. It learns what the
simulator paints: objects are upright boxes coloured by category, so it is a model of these
pictures, not of real homes.

Data: folders written by `vlpg-nav dataset render` (frames/, masks/, labels.jsonl); frames of the
"train" split of every --data folder are used, the "test" split is scored at the end. Objectives:
- retrieval: for each frame and phrase (category names and aliases), paper eq. 3 at logit scale
  100, sigmoid(100 (cos(image, "A photo of {phrase}") - cos(image, "A photo of something else"))),
  is pushed to 1 when the phrase's objects cover >= --present-share of the view and to 0 when they
  are absent (binary cross-entropy; shares in between are not scored);
- dense (for MaskCLIP boxes): each patch's value-path feature (what ClipDetector compares) against
  "a photo of a {phrase}.": sigmoid(--dense-scale (cos - --dense-threshold)) is pushed to 1 on
  patches the phrase's objects cover by >= --dense-cover and to 0 on patches they miss.
Each frame is seen as ClipEncoder sees it (shorter side resized to the resolution, centre crop)
or as ClipDetector does (the whole frame squashed to a square), half the batch each.

Debian's PyTorch, CPU only, seeded: `apt-get install python3-torch python3-pil`, then e.g.

  nice -n 10 /usr/bin/python3 server/tools/train_sim_clip.py \
      --data /tmp/ds_two_bedroom --data /tmp/ds_aws --out server/models/sim_clip \
      --vocab server/models/sim_clip/bpe_simple_vocab_16e6.txt.gz --minutes 35 --seed 1

Not run by CI.
"""

import argparse
import gzip
import html
import json
import math
import os
import random
import re
import sys
import time

import numpy as np
import torch
import torch.nn.functional as F
from PIL import Image
from torch import nn

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clip_to_safetensors import write_safetensors  # noqa: E402

CLIP_MEAN = (0.48145466, 0.4578275, 0.40821073)
CLIP_STD = (0.26862954, 0.26130258, 0.27577711)
CONTEXT = 77        # CLIP's context; the positional embedding keeps 77 rows.
TRAIN_CONTEXT = 16  # Under the causal mask the end token sees only what precedes it.
RETRIEVAL_SCALE = 100.0  # Paper eq. 3's logit scale, as ViewpointQueryOptions.
OTHER_PROMPT = "A photo of something else"


def query_prompt(phrase):
    return "A photo of " + phrase  # core/perception/query_prompt.cc


def detector_prompt(phrase):
    return "a photo of a " + phrase + "."  # ClipDetectorOptions::prompt


# ---------------------------------------------------------------- tokenizer (openai/CLIP's BPE)

def bytes_to_unicode():
    bs = list(range(ord("!"), ord("~") + 1)) + list(range(ord("¡"), ord("¬") + 1)) + \
        list(range(ord("®"), ord("ÿ") + 1))
    cs = bs[:]
    n = 0
    for b in range(256):
        if b not in bs:
            bs.append(b)
            cs.append(256 + n)
            n += 1
    return dict(zip(bs, [chr(c) for c in cs]))


class Tokenizer:
    """openai/CLIP's SimpleTokenizer for ASCII text (all our prompts are); it refuses the rest."""

    def __init__(self, merges_path):
        with gzip.open(merges_path, "rt", encoding="utf-8") as f:
            lines = f.read().split("\n")
        merges = [tuple(m.split()) for m in lines[1:49152 - 256 - 2 + 1]]
        self.byte_encoder = bytes_to_unicode()
        vocab = list(self.byte_encoder.values())
        vocab += [v + "</w>" for v in vocab] + ["".join(m) for m in merges]
        vocab += ["<|startoftext|>", "<|endoftext|>"]
        self.encoder = {v: i for i, v in enumerate(vocab)}
        self.ranks = {m: i for i, m in enumerate(merges)}
        self.sot, self.eot = self.encoder["<|startoftext|>"], self.encoder["<|endoftext|>"]
        self.pattern = re.compile(r"'s|'t|'re|'ve|'m|'ll|'d|[a-z]+|[0-9]|[^\sa-z0-9]+")

    def bpe(self, token):
        word = list(token[:-1]) + [token[-1] + "</w>"]
        while len(word) > 1:
            pairs = {(word[i], word[i + 1]) for i in range(len(word) - 1)}
            best = min(pairs, key=lambda p: self.ranks.get(p, math.inf))
            if best not in self.ranks:
                break
            merged, i = [], 0
            while i < len(word):
                if i < len(word) - 1 and (word[i], word[i + 1]) == best:
                    merged.append(word[i] + word[i + 1])
                    i += 2
                else:
                    merged.append(word[i])
                    i += 1
            word = merged
        return word

    def encode(self, text):
        if not text.isascii():
            raise ValueError(f"tokenizer: only ASCII prompts are supported, got {text!r}")
        text = re.sub(r"\s+", " ", html.unescape(html.unescape(text))).strip().lower()
        ids = []
        for token in self.pattern.findall(text):
            token = "".join(self.byte_encoder[b] for b in token.encode("utf-8"))
            ids += [self.encoder[t] for t in self.bpe(token)]
        return [self.sot] + ids + [self.eot]


# ---------------------------------------------------------------- model (openai/CLIP's shapes)

class LayerNorm(nn.LayerNorm):
    pass


class QuickGELU(nn.Module):
    def forward(self, x):
        return x * torch.sigmoid(1.702 * x)


class ResidualAttentionBlock(nn.Module):
    def __init__(self, width, heads):
        super().__init__()
        self.attn = nn.MultiheadAttention(width, heads)
        self.ln_1 = LayerNorm(width)
        self.mlp = nn.Sequential()
        self.mlp.add_module("c_fc", nn.Linear(width, width * 4))
        self.mlp.add_module("gelu", QuickGELU())
        self.mlp.add_module("c_proj", nn.Linear(width * 4, width))
        self.ln_2 = LayerNorm(width)

    def forward(self, x, mask=None):
        y = self.ln_1(x)
        x = x + self.attn(y, y, y, need_weights=False, attn_mask=mask)[0]
        return x + self.mlp(self.ln_2(x))

    def value_path(self, x):
        """MaskCLIP's dense features: the value projection and out_proj of the last block, as
        ClipTransformer::value_path (no attention mixing, no residual, no MLP)."""
        width = x.shape[-1]
        y = self.ln_1(x)
        v = F.linear(y, self.attn.in_proj_weight[2 * width:], self.attn.in_proj_bias[2 * width:])
        return self.attn.out_proj(v)


class Transformer(nn.Module):
    def __init__(self, width, layers, heads):
        super().__init__()
        self.resblocks = nn.Sequential(*[ResidualAttentionBlock(width, heads)
                                         for _ in range(layers)])


class VisionTransformer(nn.Module):
    def __init__(self, resolution, patch, width, layers, embed_dim):
        super().__init__()
        self.conv1 = nn.Conv2d(3, width, kernel_size=patch, stride=patch, bias=False)
        scale = width ** -0.5
        self.class_embedding = nn.Parameter(scale * torch.randn(width))
        grid = resolution // patch
        self.positional_embedding = nn.Parameter(scale * torch.randn(grid * grid + 1, width))
        self.ln_pre = LayerNorm(width)
        self.transformer = Transformer(width, layers, width // 64)
        self.ln_post = LayerNorm(width)
        self.proj = nn.Parameter(scale * torch.randn(width, embed_dim))

    def forward(self, x):
        """(global embedding [B, D], dense cell features [B, cells, D])."""
        x = self.conv1(x).flatten(2).permute(0, 2, 1)
        cls = self.class_embedding.expand(x.shape[0], 1, -1)
        x = self.ln_pre(torch.cat([cls, x], dim=1) + self.positional_embedding)
        x = x.permute(1, 0, 2)
        blocks = self.transformer.resblocks
        for block in blocks[:-1]:
            x = block(x)
        dense = blocks[-1].value_path(x[1:]).permute(1, 0, 2)
        x = blocks[-1](x)
        return self.ln_post(x[0]) @ self.proj, self.ln_post(dense) @ self.proj


class Clip(nn.Module):
    def __init__(self, a, vocab_size):
        super().__init__()
        self.visual = VisionTransformer(a.resolution, a.patch, a.vision_width, a.vision_layers,
                                        a.embed_dim)
        self.transformer = Transformer(a.text_width, a.text_layers, a.text_width // 64)
        self.token_embedding = nn.Embedding(vocab_size, a.text_width)
        self.positional_embedding = nn.Parameter(0.01 * torch.randn(CONTEXT, a.text_width))
        self.ln_final = LayerNorm(a.text_width)
        self.text_projection = nn.Parameter(a.text_width ** -0.5 *
                                            torch.randn(a.text_width, a.embed_dim))
        self.logit_scale = nn.Parameter(torch.tensor(math.log(RETRIEVAL_SCALE)),
                                        requires_grad=False)
        nn.init.normal_(self.token_embedding.weight, std=0.02)
        self.token_embedding.weight.requires_grad_(False)
        # Only the rows of the tokens our prompts use are trained (the full table's update would
        # cost more than the image tower); export() writes them back into token_embedding.
        self.used_tokens = None
        mask = torch.full((TRAIN_CONTEXT, TRAIN_CONTEXT), float("-inf")).triu_(1)
        self.register_buffer("causal_mask", mask, persistent=False)

    def train_tokens(self, token_ids):
        """Makes the embedding rows of 'token_ids' (every id the prompts use) trainable."""
        ids = torch.unique(token_ids)
        self.used_tokens = ids
        self.row_of = torch.full((self.token_embedding.num_embeddings,), 0, dtype=torch.long)
        self.row_of[ids] = torch.arange(len(ids))
        self.used_embedding = nn.Parameter(self.token_embedding.weight[ids].clone())

    def fold_tokens(self):
        with torch.no_grad():
            self.token_embedding.weight[self.used_tokens] = self.used_embedding

    def encode_text(self, tokens):
        """'tokens' [N, TRAIN_CONTEXT] (end token the largest id) -> [N, D]."""
        x = self.used_embedding[self.row_of[tokens]] + self.positional_embedding[:TRAIN_CONTEXT]
        x = x.permute(1, 0, 2)
        for block in self.transformer.resblocks:
            x = block(x, self.causal_mask)
        x = self.ln_final(x.permute(1, 0, 2))
        return x[torch.arange(x.shape[0]), tokens.argmax(dim=-1)] @ self.text_projection


# ---------------------------------------------------------------- data

def load_frames(folders, resolution, patch, split, max_frames):
    """load_frames_uncached() of each folder, kept in <folder>/cache_<split>_<R>_<patch>_<N>.pt."""
    parts = []
    for world, folder in enumerate(folders):
        path = os.path.join(folder, f"cache_{split}_{resolution}_{patch}_{max_frames}.pt")
        if os.path.exists(path):
            part = torch.load(path)
        else:
            part = load_frames_uncached([folder], resolution, patch, split, max_frames)
            torch.save(part, path + ".tmp")
            os.replace(path + ".tmp", path)  # Whole or absent, for a run started meanwhile.
        part = list(part)
        part[4] = torch.full_like(part[4], world)
        parts.append(part)
    return tuple(torch.cat([p[k] for p in parts]) for k in range(5)) + (
        [m for p in parts for m in p[5]],)


def load_frames_uncached(folders, resolution, patch, split, max_frames):
    """Images of both views [N, 2, 3, R, R] (uint8), per view and cell the object index + 1 that
    covers most of it with its cover [N, 2, cells], per view the share of each object
    [N, 2, 256], and each frame's world number."""
    grid = resolution // patch
    images, cell_objects, cell_cover, shares, worlds, metas = [], [], [], [], [], []
    for world, folder in enumerate(folders):
        with open(os.path.join(folder, "labels.jsonl")) as f:
            labels = [json.loads(line) for line in f]
        labels = [label for label in labels if label["split"] == split]
        labels = labels[::max(1, len(labels) // max_frames)][:max_frames]  # Spread over both sources.
        for label in labels:
            frame = Image.open(os.path.join(folder, label["frame"])).convert("RGB")
            mask = np.asarray(Image.open(os.path.join(folder, label["mask"])))
            views, objs, covers, view_shares = [], [], [], []
            for view in ("crop", "squash"):
                image, m = view_of(frame, mask, view, resolution)
                views.append(np.asarray(image).transpose(2, 0, 1))
                o, c = dominant_cells(m, grid)
                objs.append(o)
                covers.append(c)
                view_shares.append(np.bincount(m.ravel(), minlength=256) / m.size)
            images.append(np.stack(views))
            cell_objects.append(np.stack(objs))
            cell_cover.append(np.stack(covers))
            shares.append(np.stack(view_shares))
            worlds.append(world)
            metas.append(label)
    return (torch.from_numpy(np.stack(images)), torch.from_numpy(np.stack(cell_objects)),
            torch.from_numpy(np.stack(cell_cover)).float(),
            torch.from_numpy(np.stack(shares)).float(), torch.tensor(worlds), metas)


def view_of(frame, mask, view, resolution):
    """The frame as ClipEncoder ("crop": PIL bicubic shorter side, centre crop) or ClipDetector
    ("squash": the whole frame, area-averaged to a square) sees it, and the mask region it shows."""
    w, h = frame.size
    if view == "squash":
        return frame.resize((resolution, resolution), Image.BOX), mask
    side = min(w, h)
    left, top = round((w - side) / 2), round((h - side) / 2)
    scale = resolution / side
    resized = frame.resize((round(w * scale), round(h * scale)), Image.BICUBIC)
    l2, t2 = round((resized.size[0] - resolution) / 2), round((resized.size[1] - resolution) / 2)
    image = resized.crop((l2, t2, l2 + resolution, t2 + resolution))
    return image, mask[top:top + side, left:left + side]


def dominant_cells(mask, grid):
    """Per grid cell (row-major) the most frequent non-zero mask value and its share of the cell."""
    h, w = mask.shape
    rows = np.arange(h) * grid // h
    cols = np.arange(w) * grid // w
    cell = (rows[:, None] * grid + cols[None, :]).ravel()
    counts = np.bincount(cell * 256 + mask.ravel(), minlength=grid * grid * 256)
    counts = counts.reshape(grid * grid, 256)
    sizes = counts.sum(axis=1)
    counts[:, 0] = 0
    objects = counts.argmax(axis=1)
    return objects, (counts[np.arange(grid * grid), objects] / sizes).astype(np.float32)


def world_phrases(folder):
    """(object index -> category, category -> aliases) of the non-structural objects."""
    categories, aliases = {}, {}
    with open(os.path.join(folder, "labels.jsonl")) as f:
        for line in f:
            for o in json.loads(line)["objects"]:
                if o["structural"]:
                    continue
                categories[o["index"]] = o["category"]
                aliases.setdefault(o["category"], set()).update(o["aliases"])
    return categories, aliases


class Vocabulary:
    """The phrases (categories and aliases) of the training worlds and, for any world, which mask
    values (object index + 1) each phrase names. A held-out world's categories that no training
    world has cannot be learnt from our pictures (colour is what names them) and are left out."""

    def __init__(self, folders):
        phrases, categories = set(), set()
        for folder in folders:
            cats, aliases = world_phrases(folder)
            categories.update(cats.values())
            for c, al in aliases.items():
                phrases.add(c)
                phrases.update(al)
        self.phrases = sorted(phrases)
        self.categories = sorted(categories)
        self.index = {q: i for i, q in enumerate(self.phrases)}

    def names(self, folder):
        """[P, 256]: 1 where the phrase names the object of that mask value in 'folder'."""
        cats, aliases = world_phrases(folder)
        names = torch.zeros(len(self.phrases), 256)
        for obj, c in cats.items():
            for q in {c} | aliases[c]:
                if q in self.index:
                    names[self.index[q], obj + 1] = 1.0
        return names


# ---------------------------------------------------------------- training

def normalize_images(images):
    mean = torch.tensor(CLIP_MEAN).view(1, 3, 1, 1)
    std = torch.tensor(CLIP_STD).view(1, 3, 1, 1)
    return (images.float() / 255.0 - mean) / std


def tokens_of(tokenizer, texts):
    out = torch.zeros(len(texts), TRAIN_CONTEXT, dtype=torch.long)
    for i, t in enumerate(texts):
        ids = tokenizer.encode(t)
        if len(ids) > TRAIN_CONTEXT:
            raise ValueError(f"prompt {t!r} needs {len(ids)} tokens, more than {TRAIN_CONTEXT}")
        out[i, :len(ids)] = torch.tensor(ids)
    return out


def batch_losses(model, a, world_names, query_tokens, detect_tokens, other_tokens, batch, rng):
    images, cell_objects, cell_cover, shares, worlds = batch
    # The batch's phrases: every phrase of an object in view and as many others at random, so the
    # text tower runs on a few dozen prompts, not the whole vocabulary.
    in_view = torch.einsum("bpo,bo->p", world_names[worlds], shares) > 0
    others = torch.from_numpy(rng.permutation(len(in_view)))[:a.phrases_per_batch]
    chosen = torch.unique(torch.cat([in_view.nonzero()[:, 0], others]))
    world_names = world_names[:, chosen]
    query_tokens, detect_tokens = query_tokens[chosen], detect_tokens[chosen]
    image, dense = model.visual(normalize_images(images))
    image = F.normalize(image, dim=-1)
    dense = F.normalize(dense, dim=-1)
    text = F.normalize(model.encode_text(torch.cat([query_tokens, other_tokens])), dim=-1)
    query, other = text[:-1], text[-1]
    names = world_names[worlds]  # [B, P, 256]
    phrase_share = torch.einsum("bpo,bo->bp", names, shares)
    logits = RETRIEVAL_SCALE * (image @ query.T - (image @ other)[:, None])
    present = (phrase_share >= a.present_share).float()
    scored = ((phrase_share >= a.present_share) | (phrase_share == 0)).float()
    retrieval = (F.binary_cross_entropy_with_logits(logits, present, reduction="none") *
                 scored).sum() / scored.sum()

    detect = F.normalize(model.encode_text(detect_tokens), dim=-1)
    cos = torch.einsum("bcd,pd->bcp", dense, detect)
    named = torch.gather(names, 2, cell_objects[:, None, :].expand(-1, names.shape[1], -1))
    named = named.permute(0, 2, 1)  # [B, cells, P]: the cell's main object is named by p.
    cover = cell_cover[:, :, None]
    positive = named * (cover >= a.dense_cover).float()
    # A cell is negative for p when no object named by p is its main object; cells a named
    # object covers only partly are not scored.
    negative = 1.0 - named
    weight = positive * a.dense_positive_weight + negative
    dense_logits = a.dense_scale * (cos - a.dense_threshold)
    dense_loss = (F.binary_cross_entropy_with_logits(dense_logits, positive, reduction="none") *
                  weight).sum() / weight.sum()
    return retrieval, dense_loss


def sample_batch(data, rng, size):
    images, cell_objects, cell_cover, shares, worlds = data
    idx = torch.from_numpy(rng.choice(len(images), size=size, replace=False))
    view = torch.from_numpy(rng.integers(0, 2, size=size))
    take = lambda t: t[idx, view]  # noqa: E731
    batch = [take(images), take(cell_objects), take(cell_cover), take(shares), worlds[idx]]
    flip = torch.from_numpy(rng.random(size) < 0.5)
    if flip.any():  # A mirrored room is still a room; cells mirror with the image.
        grid = int(math.isqrt(batch[1].shape[1]))
        batch[0][flip] = batch[0][flip].flip(-1)
        for k in (1, 2):
            batch[k][flip] = batch[k][flip].view(-1, grid, grid).flip(-1).reshape(flip.sum(), -1)
    return batch


def evaluate(model, vocab, tokenizer, data, names):
    """Held-out figures on category names: retrieval p at >= 5% share and on absent ones, over
    the training vocabulary's categories ('names' [P, 256] of the frames' world)."""
    model.eval()
    images, _, _, shares, _, _ = data
    cats = vocab.categories
    with torch.no_grad():
        text = F.normalize(model.encode_text(tokens_of(tokenizer, [query_prompt(c) for c in cats] +
                                                       [OTHER_PROMPT])), dim=-1)
        hits_present, n_present, hits_absent, n_absent = 0, 0, 0, 0
        for start in range(0, len(images), 64):
            img, _ = model.visual(normalize_images(images[start:start + 64, 0]))
            img = F.normalize(img, dim=-1)
            p = torch.sigmoid(RETRIEVAL_SCALE * (img @ text[:-1].T - (img @ text[-1])[:, None]))
            named = names[[vocab.index[c] for c in cats]]
            share = shares[start:start + 64, 0] @ named.T
            big, absent = share >= 0.05, share == 0
            hits_present += int((p[big] > 0.9).sum())
            n_present += int(big.sum())
            hits_absent += int((p[absent] < 0.1).sum())
            n_absent += int(absent.sum())
    model.train()
    return hits_present / max(n_present, 1), hits_absent / max(n_absent, 1)


def export(model, path):
    model.fold_tokens()
    tensors = []
    for name, t in sorted(model.state_dict().items()):
        if name == "used_embedding":
            continue
        array = t.detach().to(torch.float16).contiguous().numpy()
        tensors.append((name, array.astype("<f2").tobytes(), list(array.shape)))
    return write_safetensors(path, tensors, dtype="F16")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--data", action="append", required=True, help="dataset folder (repeatable)")
    p.add_argument("--test-data", action="append", default=[],
                   help="folder whose test split is scored too (a held-out world)")
    p.add_argument("--out", required=True, help="folder for sim_clip.safetensors and train.json")
    p.add_argument("--vocab", required=True, help="bpe_simple_vocab_16e6.txt.gz")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--minutes", type=float, default=35.0, help="wall-time budget of the steps")
    p.add_argument("--max-steps", type=int, default=100000,
                   help="step budget; with a large --minutes the run is reproducible")
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--batch", type=int, default=32)
    p.add_argument("--train-frames", type=int, default=1500, help="per world, spread evenly")
    p.add_argument("--test-frames", type=int, default=300, help="per world, spread evenly")
    p.add_argument("--phrases-per-batch", type=int, default=24)
    p.add_argument("--lr", type=float, default=2e-3)
    p.add_argument("--resolution", type=int, default=128)
    p.add_argument("--patch", type=int, default=16)
    p.add_argument("--vision-width", type=int, default=64)
    p.add_argument("--vision-layers", type=int, default=3)
    p.add_argument("--text-width", type=int, default=64)
    p.add_argument("--text-layers", type=int, default=2)
    p.add_argument("--embed-dim", type=int, default=64)
    p.add_argument("--present-share", type=float, default=0.02)
    p.add_argument("--dense-cover", type=float, default=0.3)
    p.add_argument("--dense-scale", type=float, default=10.0)
    p.add_argument("--dense-threshold", type=float, default=0.3)
    p.add_argument("--dense-positive-weight", type=float, default=4.0)
    p.add_argument("--dense-weight", type=float, default=1.0)
    a = p.parse_args()

    torch.manual_seed(a.seed)
    random.seed(a.seed)
    rng = np.random.default_rng(a.seed)
    torch.set_num_threads(a.threads)
    started = time.time()
    tokenizer = Tokenizer(a.vocab)
    vocab = Vocabulary(a.data)
    world_names = torch.stack([vocab.names(f) for f in a.data])
    train = load_frames(a.data, a.resolution, a.patch, "train", a.train_frames)
    print(f"{len(train[0])} training frames, {len(vocab.phrases)} phrases, "
          f"{len(vocab.categories)} categories, loaded in {time.time() - started:.0f} s",
          flush=True)
    model = Clip(a, len(tokenizer.encoder))
    other_tokens = tokens_of(tokenizer, [OTHER_PROMPT])
    query_tokens = tokens_of(tokenizer, [query_prompt(q) for q in vocab.phrases])
    detect_tokens = tokens_of(tokenizer, [detector_prompt(q) for q in vocab.phrases])
    model.train_tokens(torch.cat([other_tokens, query_tokens, detect_tokens]))
    decay = [q for n, q in model.named_parameters() if q.requires_grad and q.ndim >= 2]
    keep = [q for n, q in model.named_parameters() if q.requires_grad and q.ndim < 2]
    opt = torch.optim.AdamW([{"params": decay, "weight_decay": 0.05},
                             {"params": keep, "weight_decay": 0.0}], lr=a.lr)
    budget_s, warmup = a.minutes * 60.0, 100
    train_start, step = time.time(), 0
    while step < a.max_steps and time.time() - train_start < budget_s:
        # The schedule follows whichever budget runs out first: with --max-steps and a large
        # --minutes it follows the steps only, and a run is reproducible on any machine.
        progress = max((time.time() - train_start) / budget_s, step / a.max_steps)
        lr = a.lr * min(1.0, (step + 1) / warmup) * 0.5 * (1 + math.cos(math.pi * min(progress, 1)))
        for group in opt.param_groups:
            group["lr"] = lr
        batch = sample_batch(train[:5], rng, a.batch)
        retrieval, dense = batch_losses(model, a, world_names, query_tokens, detect_tokens,
                                        other_tokens, batch, rng)
        loss = retrieval + a.dense_weight * dense
        opt.zero_grad()
        loss.backward()
        torch.nn.utils.clip_grad_norm_(model.parameters(), 1.0)
        opt.step()
        step += 1
        if step % 50 == 0:
            print(f"step {step} ({time.time() - train_start:.0f} s) lr {lr:.2e} "
                  f"retrieval {retrieval.item():.4f} dense {dense.item():.4f}", flush=True)
    train_s = time.time() - train_start
    os.makedirs(a.out, exist_ok=True)
    size = export(model, os.path.join(a.out, "sim_clip.safetensors"))
    report = {"steps": step, "train_wall_s": round(train_s, 1), "threads": a.threads,
              "bytes": size, "args": vars(a), "held_out": {}}
    for folder in a.data + a.test_data:
        held = load_frames([folder], a.resolution, a.patch, "test", a.test_frames)
        present, absent = evaluate(model, vocab, tokenizer, held, vocab.names(folder))
        report["held_out"][folder] = {"frames": len(held[0]), "p_gt_0.9_at_5pct": present,
                                      "p_lt_0.1_absent": absent}
        print(f"held out {folder}: {len(held[0])} frames, p > 0.9 at >= 5% share {present:.3f}, "
              f"p < 0.1 absent {absent:.3f}", flush=True)
    with open(os.path.join(a.out, "train.json"), "w") as f:
        json.dump(report, f, indent=1)
    print(f"wrote {size / 2**20:.1f} MiB after {step} steps in {train_s / 60:.1f} min", flush=True)


if __name__ == "__main__":
    main()
