"""Train the shipped translator: ``python -m nl2ltl.train --out nl2ltl/weights/tagger.safetensors``.

Generates the training corpus (``nl2ltl.corpus``, train split only: held-out idioms never reach
training), trains the tagging network of :mod:`nl2ltl.model` with torch on the numbers' roles,
logs each epoch's exact match on a development slice of the train distribution, keeps the last
epoch's weights, and writes them as safetensors (float16 embeddings, float32 elsewhere) with the
vocabulary in the metadata, plus a JSON log beside it. A run on 2 CPU cores takes a few minutes;
the budget is 60 minutes. Needs the ``nl-train`` extra (torch).

Options beyond the defaults: ``--vectors`` adds the pretrained word vectors of
:mod:`nl2ltl.vectors`, where ``--vector-dropout P`` hides the word and n-grams of that share of
the tokens that have a vector, so the network learns to read a word from its vector, as it must
for an unseen one. ``--rule-roles`` adds, for each number, the roles the rule baseline's reading
of the whole command gives its id (robot, place, predecessor, successor;
:func:`nl2ltl.lexicon.rule_roles`), so the network learns where to trust the baseline's clause
splits, lists and follow-ups. ``--combine A B C --out X`` trains nothing and writes trained
taggers as one ensemble (:class:`nl2ltl.model.TaggerEnsemble`).
"""

from __future__ import annotations

import argparse
import contextlib
import json
import sys
import time
from collections import Counter
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from nl2ltl.lexicon import CLASSES, RULE_ROLES, lexicon_features, number_cues, rule_roles
from nl2ltl.model import (
    NUM,
    NUMBER_FEATURES,
    TRAINED_NGRAMS,
    UNK,
    Tagger,
    char_ngrams,
    number_features,
    word_ids,
)
from nl2ltl.schema import UnknownIdError, canonical_json, parse_user_message
from nl2ltl.tagging import LABELS, decode, expand, labels_from_spans, tokenize
from nl2ltl.vectors import WordVectors, default_vectors

__all__ = ["TrainConfig", "main", "train", "trained_ngrams"]


@dataclass(frozen=True, slots=True)
class TrainConfig:
    """Everything a training run depends on (the CLI's options)."""

    seed: int = 0
    corpus_seed: int = 1
    train_rows: int = 24000
    dev_rows: int = 1000
    epochs: int = 12
    batch_size: int = 64
    lr: float = 3e-3
    dim: int = 64
    hidden: int = 96
    layers: int = 2
    buckets: int = 4096
    min_count: int = 2
    word_dropout: float = 0.1
    lexicon: bool = True
    vectors: bool = False
    vector_dropout: float = 0.0
    rule_roles: bool = False
    threads: int = 2

    def __post_init__(self) -> None:
        for name in ("word_dropout", "vector_dropout"):
            v = getattr(self, name)
            if not 0.0 <= v <= 1.0:
                raise ValueError(f"TrainConfig: {name} must be in [0, 1], got {v!r}")
        if self.epochs < 1:
            raise ValueError(f"TrainConfig: epochs must be at least 1, got {self.epochs!r}")
        if self.vector_dropout and not self.vectors:
            raise ValueError(
                "TrainConfig: vector_dropout acts on the word vectors: add vectors=True (--vectors)"
            )


def _rows_to_examples(rows: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    out = []
    for row in rows:
        text, env = parse_user_message(row["messages"][1]["content"])
        toks = tokenize(text)
        out.append(
            {
                "text": text,
                "tokens": toks,
                "labels": labels_from_spans(toks, row["spans"]),
                "env": env,
                "answer": row["messages"][2]["content"],
            }
        )
    return out


def _build_vocab(examples: Sequence[dict[str, Any]], min_count: int) -> dict[str, int]:
    counts = Counter(t.text for ex in examples for t in ex["tokens"] if not t.is_number)
    vocab = {"<pad>": 0, "<unk>": 1, "<num>": 2}
    for word, c in sorted(counts.items(), key=lambda kv: (-kv[1], kv[0])):
        if c >= min_count:
            vocab[word] = len(vocab)
    return vocab


def _net(cfg: TrainConfig, vocab_size: int, vector_dims: int = 0) -> Any:
    import torch
    from torch import nn

    class Net(nn.Module):
        def __init__(self) -> None:
            super().__init__()
            self.word = nn.Embedding(vocab_size, cfg.dim, padding_idx=0)
            self.char = nn.EmbeddingBag(cfg.buckets + 1, cfg.dim, mode="mean", padding_idx=0)
            self.num = nn.Linear(NUMBER_FEATURES, cfg.dim)
            self.lex = nn.Linear(len(CLASSES), cfg.dim, bias=False) if cfg.lexicon else None
            self.rule = nn.Linear(len(RULE_ROLES), cfg.dim, bias=False) if cfg.rule_roles else None
            self.vec = nn.Linear(vector_dims, cfg.dim, bias=False) if vector_dims else None
            self.gru = nn.GRU(
                cfg.dim, cfg.hidden, num_layers=cfg.layers, bidirectional=True, batch_first=True
            )
            self.head = nn.Sequential(
                nn.Linear(2 * cfg.hidden, cfg.dim), nn.Tanh(), nn.Linear(cfg.dim, len(LABELS))
            )

        def forward(self, words, grams, offsets, feats, lex, vec, roles, lengths, positions):  # type: ignore[no-untyped-def]
            chars = self.char(grams, offsets).reshape(words.shape[0], words.shape[1], -1)
            x = self.word(words) + chars + self.num(feats)
            if self.lex is not None:
                x = x + self.lex(lex)
            if self.vec is not None:
                x = x + self.vec(vec)
            if self.rule is not None:
                x = x + self.rule(roles)
            packed = nn.utils.rnn.pack_padded_sequence(
                x, lengths, batch_first=True, enforce_sorted=False
            )
            out, _ = self.gru(packed)
            out, _ = nn.utils.rnn.pad_packed_sequence(out, batch_first=True)
            flat = out.reshape(-1, out.shape[-1])[positions]
            return self.head(flat)

    torch.manual_seed(cfg.seed)
    return Net()


def _featurize(
    examples: Sequence[dict[str, Any]],
    vocab: dict[str, int],
    cfg: TrainConfig,
    vectors: WordVectors | None = None,
) -> None:
    """Attach each example's network inputs once (word ids, n-gram ids, number features, word
    classes, and as configured rule roles and word vectors)."""
    for ex in examples:
        toks = ex["tokens"]
        ex["words"] = word_ids(toks, vocab)
        ex["grams"] = [[0] if t.is_number else char_ngrams(t.text, cfg.buckets) for t in toks]
        ex["feats"] = [number_features(toks, i) for i in range(len(toks))]
        ex["numbers"] = [i for i, t in enumerate(toks) if t.is_number]
        ex["lex"] = lexicon_features(ex["text"], toks)
        ex["roles"] = rule_roles(ex["text"], toks) if cfg.rule_roles else None
        ex["vec"] = None if vectors is None else vectors.token_vectors(toks).astype(np.float16)


def _batch(
    examples: Sequence[dict[str, Any]],
    *,
    word_dropout: float = 0.0,
    vector_dropout: float = 0.0,
    rng: Any = None,
) -> Any:
    """Padded network inputs; ``word_dropout`` replaces that share of known words by the
    unknown word, so the network also learns to read words from their n-grams and context.
    ``vector_dropout`` hides that share of the tokens that have a pretrained word vector (word
    and n-grams both), so the network learns to read such a token from its vector alone, as it
    must for an unseen word."""
    import torch

    n = max(len(ex["words"]) for ex in examples)
    words = np.zeros((len(examples), n), np.int64)
    feats = np.zeros((len(examples), n, NUMBER_FEATURES), np.float32)
    lex = np.zeros((len(examples), n, len(CLASSES)), np.float32)
    flat: list[int] = []
    offsets: list[int] = []
    positions: list[int] = []
    labels: list[int] = []
    lengths: list[int] = []
    roles = None
    if examples[0]["roles"] is not None:
        roles = np.zeros((len(examples), n, len(RULE_ROLES)), np.float32)
    vec = None
    if examples[0]["vec"] is not None:
        vec = np.zeros((len(examples), n, examples[0]["vec"].shape[1]), np.float32)
    for b, ex in enumerate(examples):
        k = len(ex["words"])
        lengths.append(k)
        words[b, :k] = ex["words"]
        hide = np.zeros(k, bool)
        if vector_dropout > 0 and ex["vec"] is not None:  # words with a vector, at that rate
            is_word = np.asarray(ex["words"]) != NUM
            hide |= ex["vec"].any(axis=1) & is_word & (rng.random(k) < vector_dropout)
        words[b, :k][hide] = UNK
        grams = ex["grams"]
        if vec is not None:
            vec[b, :k] = ex["vec"]
        for i in range(n):  # one n-gram bag per (row, position); padding positions get [0]
            offsets.append(len(flat))
            flat.extend(grams[i] if i < k and not hide[i] else (0,))
        feats[b, :k] = ex["feats"]
        lex[b, :k] = ex["lex"]
        if roles is not None:
            roles[b, :k] = ex["roles"]
        positions.extend(b * n + i for i in ex["numbers"])
        labels.extend(ex["labels"])
    if word_dropout > 0:
        drop = (rng.random(words.shape) < word_dropout) & (words > NUM)
        words[drop] = UNK
    return (
        torch.from_numpy(words),
        torch.tensor(flat, dtype=torch.long),
        torch.tensor(offsets, dtype=torch.long),
        torch.from_numpy(feats),
        torch.from_numpy(lex),
        torch.from_numpy(vec) if vec is not None else None,
        torch.from_numpy(roles) if roles is not None else None,
        torch.tensor(lengths),
        torch.tensor(positions, dtype=torch.long),
        torch.tensor(labels, dtype=torch.long),
    )


def trained_ngrams(examples: Sequence[dict[str, Any]], buckets: int) -> np.ndarray:
    """``(buckets + 1,)`` uint8: 1 for the character n-gram buckets that the featurised
    ``examples`` use; 0 for the rest and for the padding row 0. Only those rows are trained;
    :class:`nl2ltl.model.Tagger` reads no other."""
    used = np.zeros(buckets + 1, np.uint8)
    for ex in examples:
        for grams in ex["grams"]:
            used[grams] = 1
    used[0] = 0
    return used


def _export(net: Any, vocab: dict[str, int], cfg: TrainConfig) -> dict[str, np.ndarray]:
    out: dict[str, np.ndarray] = {}
    for name, tensor in net.state_dict().items():
        arr = tensor.detach().cpu().numpy().copy()  # a copy: the live tensor goes on training
        if name.startswith("gru."):
            base, layer = name[4:].rsplit("_l", 1)  # weight_ih_l0_reverse -> weight_ih, 0_reverse
            k, _, rev = layer.partition("_")
            name = f"gru.l{k}.{base}{'_' + rev if rev else ''}"
        out[name] = arr
    return out


def _save(
    weights: dict[str, np.ndarray],
    vocab: dict[str, int],
    cfg: TrainConfig,
    path: Path,
    vectors: WordVectors | None = None,
    trained: np.ndarray | None = None,
) -> None:
    """Write a tagger; ``trained`` (:func:`trained_ngrams`) is stored as ``char.trained``."""
    from safetensors.numpy import save_file

    stored: dict[str, np.ndarray] = {
        k: (v.astype(np.float16) if k in ("word.weight", "char.weight") else v.astype(np.float32))
        for k, v in weights.items()
    }
    if trained is not None:
        stored[TRAINED_NGRAMS] = np.asarray(trained, np.uint8)
    meta = {
        "format": "nl2ltl-tagger-1",
        "vocab": json.dumps(vocab),
        "buckets": str(cfg.buckets),
        "layers": str(cfg.layers),
        "labels": json.dumps(list(LABELS)),
        "config": json.dumps(asdict(cfg)),
    }
    if vectors is not None:
        meta["vectors"] = vectors.digest
    path.parent.mkdir(parents=True, exist_ok=True)
    save_file(stored, str(path), metadata=meta)


def _exact(tagger: Tagger, examples: Sequence[dict[str, Any]]) -> float:
    ok = 0
    for ex in examples:
        cues = number_cues(ex["text"], ex["tokens"])
        labels = decode(tagger.log_probs(ex["tokens"], ex["text"]), cues=cues)
        # A number misread as a place the environment lacks raises: a miss.
        with contextlib.suppress(UnknownIdError):
            ok += canonical_json(expand(ex["tokens"], labels, ex["env"])) == ex["answer"]
    return ok / len(examples) if examples else 1.0


def train(cfg: TrainConfig, out: Path, *, log=print) -> dict[str, Any]:  # type: ignore[no-untyped-def]
    """Run one training; returns the log (also written next to ``out`` as JSON)."""
    import torch

    from nl2ltl.corpus import generate_rows

    torch.set_num_threads(cfg.threads)
    start = time.perf_counter()
    rows = generate_rows(seed=cfg.corpus_seed, split="train", count=cfg.train_rows + cfg.dev_rows)
    examples = _rows_to_examples(rows)
    rng = np.random.default_rng(cfg.seed)
    order = rng.permutation(len(examples))
    dev = [examples[i] for i in order[: cfg.dev_rows]]
    train_set = [examples[i] for i in order[cfg.dev_rows :]]
    vocab = _build_vocab(train_set, cfg.min_count)
    vectors = default_vectors() if cfg.vectors else None
    _featurize(train_set, vocab, cfg, vectors)
    trained = trained_ngrams(train_set, cfg.buckets)
    net = _net(cfg, len(vocab), vectors.dims if vectors is not None else 0)
    opt = torch.optim.Adam(net.parameters(), lr=cfg.lr)
    steps_per_epoch = (len(train_set) + cfg.batch_size - 1) // cfg.batch_size
    sched = torch.optim.lr_scheduler.OneCycleLR(
        opt, max_lr=cfg.lr, total_steps=cfg.epochs * steps_per_epoch
    )
    loss_fn = torch.nn.CrossEntropyLoss()
    history: list[dict[str, Any]] = []

    def dev_exact(weights: dict[str, np.ndarray]) -> float:
        tagger = Tagger(
            {**weights, TRAINED_NGRAMS: trained},
            vocab=vocab,
            buckets=cfg.buckets,
            layers=cfg.layers,
            vectors=vectors,
        )
        return _exact(tagger, dev)

    log(
        f"{len(train_set)} training rows, {len(dev)} dev rows, vocabulary {len(vocab)}"
        + (f", {len(vectors.words)} word vectors" if vectors is not None else "")
    )
    for epoch in range(cfg.epochs):
        net.train()
        perm = rng.permutation(len(train_set))
        total = 0.0
        for b in range(steps_per_epoch):
            chunk = [train_set[i] for i in perm[b * cfg.batch_size : (b + 1) * cfg.batch_size]]
            *inputs, labels = _batch(
                chunk,
                word_dropout=cfg.word_dropout,
                vector_dropout=cfg.vector_dropout,
                rng=rng,
            )
            loss = loss_fn(net(*inputs), labels)
            opt.zero_grad()
            loss.backward()
            torch.nn.utils.clip_grad_norm_(net.parameters(), 5.0)
            opt.step()
            sched.step()
            total += loss.item()
        net.eval()
        weights = _export(net, vocab, cfg)
        acc = dev_exact(weights)
        entry = {
            "epoch": epoch + 1,
            "loss": total / steps_per_epoch,
            "dev_exact": acc,
            "seconds": time.perf_counter() - start,
        }
        history.append(entry)
        log(
            f"epoch {epoch + 1}/{cfg.epochs}  loss {entry['loss']:.4f}  dev exact {acc:.4f}  "
            f"{entry['seconds']:.0f} s"
        )
    _save(weights, vocab, cfg, out, vectors, trained)
    record = {
        "config": asdict(cfg),
        "history": history,
        "dev_exact": history[-1]["dev_exact"],
        "seconds": time.perf_counter() - start,
        "bytes": out.stat().st_size,
    }
    out.with_suffix(".json").write_text(json.dumps(record, indent=1) + "\n", encoding="utf-8")
    return record


def main(argv: Sequence[str] | None = None) -> int:
    """The command line; exit 0 ok, 2 usage error."""
    defaults = TrainConfig()
    p = argparse.ArgumentParser(prog="python -m nl2ltl.train", description=__doc__.splitlines()[0])
    p.add_argument("--out", required=True, help="safetensors file to write")
    p.add_argument(
        "--combine",
        nargs="+",
        metavar="FILE",
        help="train nothing: write these trained taggers to --out as one ensemble",
    )
    for name, value in asdict(defaults).items():
        flag = f"--{name.replace('_', '-')}"
        if isinstance(value, bool):
            p.add_argument(flag, action=argparse.BooleanOptionalAction, default=value)
        else:
            p.add_argument(flag, type=type(value), default=value)
    args = p.parse_args(argv)
    if args.combine:
        from nl2ltl.model import combine

        try:
            combine(args.combine, args.out)
        except (OSError, ValueError) as err:
            print(f"nl2ltl.train --combine: {err}", file=sys.stderr)
            return 2
        print(f"wrote {args.out}: an ensemble of {len(args.combine)} taggers", file=sys.stderr)
        return 0
    try:
        cfg = TrainConfig(**{k: getattr(args, k) for k in asdict(defaults)})
    except ValueError as err:
        print(f"nl2ltl.train: {err}", file=sys.stderr)
        return 2
    try:
        import torch  # noqa: F401
    except ImportError:
        print(
            "nl2ltl.train needs torch: pip install '.[nl-train]' in the ltlshield checkout",
            file=sys.stderr,
        )
        return 2
    rec = train(cfg, Path(args.out), log=lambda m: print(m, file=sys.stderr, flush=True))
    print(
        f"wrote {args.out} ({rec['bytes'] / 1e6:.1f} MB): dev exact {rec['dev_exact']:.4f} "
        f"in {rec['seconds']:.0f} s",
        file=sys.stderr,
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
