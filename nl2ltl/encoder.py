"""A pretrained text encoder with the number-role head: words the corpus never had.

The shipped tagger (:mod:`nl2ltl.model`) knows the words of the training corpus and guesses the
rest from their letters. An idiom that the corpus holds out ("contingent on", "has no business
at") means nothing to it. A BERT-family encoder pretrained on general English brings that
knowledge: :class:`EncoderTagger` reads the command with the first layers of such an encoder, and
a small head scores each number's role from the encoder's state at the number's first word piece
and the same surface features the shipped tagger uses (:func:`nl2ltl.model.number_features`). The
decoding, expansion and checks are the shipped tagger's, so every output still parses.

A trained encoder tagger is a folder (:func:`save_encoder_tagger`):

- ``model.safetensors``: the encoder's and the head's weights (read without pickle);
- ``config.json``: the encoder's configuration (Hugging Face ``BertConfig``), plus ``nl2ltl``:
  the head's sizes and how it was trained;
- ``tokenizer.json``: the encoder's word-piece tokenizer (Hugging Face ``tokenizers``).

Inference runs the linear layers with int8 weights (``torch.ao.quantization.quantize_dynamic``),
about twice as fast on one core. It needs the ``encoder`` extra (torch, transformers, tokenizers).
Train one with ``python -m nl2ltl.training.train_encoder`` (:mod:`nl2ltl.training.train_encoder`).
"""

from __future__ import annotations

import json
import warnings
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from nl2ltl.model import NUMBER_FEATURES, number_features
from nl2ltl.tagging import LABELS, Token

__all__ = [
    "EncoderTagger",
    "EncoderTaggerError",
    "featurize",
    "is_encoder_tagger",
    "network_inputs",
    "number_pieces",
    "save_encoder_tagger",
]

_FORMAT = "nl2ltl-encoder-tagger-1"
#: Commands are cut to this many word pieces (BERT's own limit).
MAX_PIECES = 512


class EncoderTaggerError(ValueError):
    """An encoder tagger folder is missing, incomplete or of another format."""


def number_pieces(tokens: Sequence[Token], offsets: Sequence[tuple[int, int]]) -> list[int]:
    """The index of the first word piece that overlaps each number token of ``tokens``.

    ``offsets`` are the pieces' character spans (special tokens have empty spans). A number cut
    off by :data:`MAX_PIECES` gets the last piece."""
    out = []
    for t in tokens:
        if not t.is_number:
            continue
        found = next(
            (k for k, (s, e) in enumerate(offsets) if e > s and e > t.start and s < t.end),
            len(offsets) - 1,
        )
        out.append(found)
    return out


def _read_config(path: Path) -> dict[str, Any] | None:
    """The ``config.json`` of an encoder tagger folder, or None if ``path`` is not one."""
    try:
        meta = json.loads((path / "config.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    if isinstance(meta, dict) and meta.get("nl2ltl", {}).get("format") == _FORMAT:
        return meta
    return None


def is_encoder_tagger(path: str | Path) -> bool:
    """Whether ``path`` is a folder written by :func:`save_encoder_tagger`."""
    return _read_config(Path(path)) is not None


def featurize(
    tokens: Sequence[Token], text: str, tokenizer: Any
) -> tuple[list[int], list[int], list[list[float]]]:
    """A command as the network reads it: its word-piece ids (cut to :data:`MAX_PIECES`), the
    first piece of each number and each number's surface features."""
    enc = tokenizer.encode(text)
    pieces = number_pieces(tokens, enc.offsets[:MAX_PIECES])
    feats = [number_features(tokens, i) for i, t in enumerate(tokens) if t.is_number]
    return enc.ids[:MAX_PIECES], pieces, feats


def network_inputs(commands: Sequence[tuple[Any, ...]]) -> tuple[Any, ...]:
    """The network's inputs for a batch of :func:`featurize` results: padded ids, their mask,
    and for every number its command's row, its first piece and its features."""
    import torch

    width = max(len(c[0]) for c in commands)
    ids = torch.zeros(len(commands), width, dtype=torch.long)
    mask = torch.zeros(len(commands), width, dtype=torch.long)
    rows: list[int] = []
    pieces: list[int] = []
    feats: list[list[float]] = []
    for k, (piece_ids, pos, f, *_) in enumerate(commands):
        ids[k, : len(piece_ids)] = torch.tensor(piece_ids)
        mask[k, : len(piece_ids)] = 1
        rows += [k] * len(pos)
        pieces += pos
        feats += f
    return (
        ids,
        mask,
        torch.tensor(rows, dtype=torch.long),
        torch.tensor(pieces, dtype=torch.long),
        torch.tensor(feats, dtype=torch.float32).reshape(-1, NUMBER_FEATURES),
    )


def build_network(config: Any, hidden: int) -> Any:
    """The torch network: a ``BertModel`` without pooler, then the number-role head."""
    import torch
    from transformers import BertModel

    class EncoderNet(torch.nn.Module):
        def __init__(self) -> None:
            super().__init__()
            self.encoder = BertModel(config, add_pooling_layer=False)
            self.dropout = torch.nn.Dropout(0.1)
            self.head = torch.nn.Sequential(
                torch.nn.Linear(config.hidden_size + NUMBER_FEATURES, hidden),
                torch.nn.GELU(),
                torch.nn.Linear(hidden, len(LABELS)),
            )

        def forward(self, ids, mask, rows, pieces, feats):  # type: ignore[no-untyped-def]
            """Label logits for each number: ``rows``/``pieces`` index its first piece."""
            h = self.encoder(input_ids=ids, attention_mask=mask).last_hidden_state
            return self.head(torch.cat([self.dropout(h[rows, pieces]), feats], dim=1))

    return EncoderNet()


def save_encoder_tagger(
    net: Any, tokenizer_json: str, out: str | Path, info: dict[str, Any]
) -> Path:
    """Write ``net`` (from :func:`build_network`), its tokenizer and ``info`` as a folder."""
    from safetensors.torch import save_file

    p = Path(out)
    p.mkdir(parents=True, exist_ok=True)
    state = {k: v.detach().contiguous() for k, v in net.state_dict().items()}
    save_file(state, str(p / "model.safetensors"), metadata={"format": _FORMAT})
    config = net.encoder.config.to_dict()
    config["nl2ltl"] = {"format": _FORMAT, "head_hidden": net.head[0].out_features, **info}
    (p / "config.json").write_text(json.dumps(config, indent=1) + "\n", encoding="utf-8")
    (p / "tokenizer.json").write_text(tokenizer_json, encoding="utf-8")
    return p


class EncoderTagger:
    """A trained encoder tagger (a folder of :func:`save_encoder_tagger`); the interface of
    :class:`nl2ltl.model.Tagger`.

    Args:
        path: the folder.
        quantize: run the linear layers with int8 weights (faster on a CPU; the default).
        threads: torch threads while tagging (1: the latency the docs quote).
    """

    def __init__(self, path: str | Path, *, quantize: bool = True, threads: int = 1) -> None:
        try:
            import torch
            from safetensors.torch import load_file
            from tokenizers import Tokenizer
            from transformers import BertConfig
        except ImportError as err:
            raise EncoderTaggerError(
                "an encoder tagger needs torch, transformers and tokenizers: "
                "pip install '.[encoder]' in the ltlshield checkout"
            ) from err
        p = Path(path)
        raw = _read_config(p)
        if raw is None:
            raise EncoderTaggerError(
                f"{p} is not an encoder tagger folder (config.json of format {_FORMAT}); "
                "train one with python -m nl2ltl.training.train_encoder --out FOLDER"
            )
        for name in ("model.safetensors", "tokenizer.json"):
            if not (p / name).is_file():
                raise EncoderTaggerError(f"{p}: {name} is missing; retrain or copy the folder")
        self.info: dict[str, Any] = raw.pop("nl2ltl")
        net = build_network(BertConfig(**raw), int(self.info["head_hidden"]))
        try:
            net.load_state_dict(load_file(str(p / "model.safetensors")))
        except RuntimeError as err:
            raise EncoderTaggerError(f"{p}: the weights do not fit config.json: {err}") from err
        net.eval()
        if quantize:
            with warnings.catch_warnings():  # torch 2.13 announces torchao as the successor
                warnings.simplefilter("ignore", DeprecationWarning)
                warnings.simplefilter("ignore", UserWarning)
                net = torch.ao.quantization.quantize_dynamic(
                    net, {torch.nn.Linear}, dtype=torch.qint8
                )
        self.net = net
        self.path = p
        self.threads = threads
        self.tokenizer = Tokenizer.from_file(str(p / "tokenizer.json"))
        self.tokenizer.no_truncation()
        self.tokenizer.no_padding()

    def log_probs(self, tokens: Sequence[Token], text: str = "") -> np.ndarray:
        """``(numbers, len(LABELS))`` log-probabilities of each number token's label."""
        import torch

        if not any(t.is_number for t in tokens):
            return np.zeros((0, len(LABELS)), np.float32)
        inputs = network_inputs([featurize(tokens, text, self.tokenizer)])
        old = torch.get_num_threads()
        torch.set_num_threads(self.threads)
        try:
            with torch.inference_mode():
                out: np.ndarray = torch.log_softmax(self.net(*inputs), dim=1).numpy()
        finally:
            torch.set_num_threads(old)
        return out
