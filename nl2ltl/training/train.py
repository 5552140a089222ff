"""Train the shipped translator's tagger: ``python -m nl2ltl.training.train --out FILE``.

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
import json
import sys
import time
from collections import Counter
from collections.abc import Sequence
from dataclasses import asdict
from pathlib import Path
from typing import Any

import numpy as np

from nl2ltl.lexicon import lexicon_features, rule_roles
from nl2ltl.model import (
    TRAINED_NGRAMS,
    Tagger,
    char_ngrams,
    number_features,
    word_ids,
)
from nl2ltl.tagging import LABELS
from nl2ltl.training.config import TrainConfig
from nl2ltl.training.examples import exact_match, rows_to_examples
from nl2ltl.training.network import export_weights, make_batch, network
from nl2ltl.vectors import WordVectors, default_vectors

__all__ = ["TrainConfig", "main", "train"]


def _build_vocab(examples: Sequence[dict[str, Any]], min_count: int) -> dict[str, int]:
    counts = Counter(t.text for ex in examples for t in ex["tokens"] if not t.is_number)
    vocab = {"<pad>": 0, "<unk>": 1, "<num>": 2}
    for word, c in sorted(counts.items(), key=lambda kv: (-kv[1], kv[0])):
        if c >= min_count:
            vocab[word] = len(vocab)
    return vocab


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


def train(cfg: TrainConfig, out: Path, *, log=print) -> dict[str, Any]:  # type: ignore[no-untyped-def]
    """Run one training; returns the log (also written next to ``out`` as JSON)."""
    import torch

    from nl2ltl.corpus import generate_rows

    torch.set_num_threads(cfg.threads)
    start = time.perf_counter()
    rows = generate_rows(seed=cfg.corpus_seed, split="train", count=cfg.train_rows + cfg.dev_rows)
    examples = rows_to_examples(rows)
    rng = np.random.default_rng(cfg.seed)
    order = rng.permutation(len(examples))
    dev = [examples[i] for i in order[: cfg.dev_rows]]
    train_set = [examples[i] for i in order[cfg.dev_rows :]]
    vocab = _build_vocab(train_set, cfg.min_count)
    vectors = default_vectors() if cfg.vectors else None
    _featurize(train_set, vocab, cfg, vectors)
    trained = trained_ngrams(train_set, cfg.buckets)
    net = network(cfg, len(vocab), vectors.dims if vectors is not None else 0)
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
        return exact_match(tagger, dev)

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
            *inputs, labels = make_batch(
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
        weights = export_weights(net)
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
    p = argparse.ArgumentParser(
        prog="python -m nl2ltl.training.train", description=__doc__.splitlines()[0]
    )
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
            print(f"nl2ltl.training.train --combine: {err}", file=sys.stderr)
            return 2
        print(f"wrote {args.out}: an ensemble of {len(args.combine)} taggers", file=sys.stderr)
        return 0
    try:
        cfg = TrainConfig(**{k: getattr(args, k) for k in asdict(defaults)})
    except ValueError as err:
        print(f"nl2ltl.training.train: {err}", file=sys.stderr)
        return 2
    try:
        import torch  # noqa: F401
    except ImportError:
        print(
            "nl2ltl.training.train needs torch: pip install '.[nl-train]' in the ltlshield "
            "checkout",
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
