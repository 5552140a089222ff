"""Translators from an operator's text to clause objects, and the default one that ships.

``translate(text, num_agents=..., num_tasks=..., num_depots=...)`` uses the shipped tagger
(:mod:`nl2ltl.model`, weights inside the package, loaded once on first use). Every translator
has ``translate(text, env) -> list[dict]``; :func:`get_translator` builds one from a name:

- ``default``: the shipped tagger; ``tagger:PATH`` the same network with other weights;
- ``encoder:FOLDER``: a pretrained encoder fine-tuned as a tagger by
  :mod:`nl2ltl.training.train_encoder` (extra ``encoder``);
- ``mix:A+B``: the taggers ``A`` and ``B`` (each ``default``, ``tagger:PATH`` or
  ``encoder:FOLDER``; two or more) with their label probabilities averaged;
- ``rules``: the hand-written rule baseline (:mod:`nl2ltl.rules`);
- ``hf:PATH``: a Hugging Face causal LM fine-tuned by :mod:`nl2ltl.llm.finetune` (extra ``llm``).

Ids outside the environment are never returned: the rule is reported as
:class:`~nl2ltl.schema.UnknownIdError`, which names the id.

>>> translate("Robot 3 must never enter task 5.", num_agents=10, num_tasks=20, num_depots=4)
[{'type': 'safety', 'agent_id': 3, 'node_id': 9}]
>>> translate("", num_agents=10, num_tasks=20, num_depots=4)
[]
"""

from __future__ import annotations

from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol

from nl2ltl.normalise import normalise
from nl2ltl.schema import Environment, TranslationError, check_clauses
from nl2ltl.tagging import Token, decode, expand, tokenize

if TYPE_CHECKING:
    import numpy as np

# numpy and the network (nl2ltl.model, nl2ltl.lexicon) are imported by the tagger translator
# when it is built or reads, so that the rule baseline and a command's start-up go without them.

__all__ = [
    "UNSURE_BELOW",
    "TaggerTranslator",
    "Translator",
    "default_weights",
    "get_translator",
    "translate",
    "translate_with_confidence",
]

#: A :meth:`TaggerTranslator.confidence` below this marks a command for a second look.
UNSURE_BELOW = 0.5


class Translator(Protocol):
    """Anything that turns a command into clause objects for an environment."""

    def translate(self, text: str, env: Environment) -> list[dict[str, Any]]: ...


def default_weights() -> Path:
    """The shipped weights file (inside the installed package)."""
    return Path(str(resources.files("nl2ltl") / "weights" / "tagger.safetensors"))


class TaggerTranslator:
    """Numbers tagged with roles by the network, decoded into complete statements, expanded.

    The text is normalised first (:func:`nl2ltl.normalise.normalise`): number words that name
    ids become digits, times lose their numbers, misspelt id nouns are spelt right, ranges and
    sets of ids ("robots 0 through 4", "every robot except 2") are written out as lists.

    Args:
        path: a weights file written by ``python -m nl2ltl.training.train``; default: the
            shipped one.
        tagger: instead of ``path``, any object with the tagger interface (``log_probs``).
    """

    def __init__(self, path: str | Path | None = None, *, tagger: Any = None) -> None:
        if tagger is not None:
            if path is not None:
                raise ValueError("TaggerTranslator takes a path or a tagger, not both")
            self.path = None
            self.tagger = tagger
            return
        from nl2ltl.model import load_tagger

        p = Path(path) if path is not None else default_weights()
        if not p.is_file():
            raise TranslationError(
                f"no translator weights at {p}: train them with "
                f"'python -m nl2ltl.training.train --out {p}'"
            )
        self.path = p
        self.tagger = load_tagger(p)

    def translate(self, text: str, env: Environment) -> list[dict[str, Any]]:
        return self.translate_with_confidence(text, env)[0]

    def confidence(self, text: str) -> float:
        """How sure the tagger is of its reading: the smallest probability of a label the
        decoder chose, over the command's numbers (1.0 for a command without numbers).

        Below :data:`UNSURE_BELOW`, a second look is worth it: on fresh draws of the corpus
        such commands are about 5% of the simple ones and hold about 80% of their errors
        (``docs/experiments.md``).
        """
        _, log_probs, labels = self._read(text)
        return _confidence(log_probs, labels)

    def translate_with_confidence(
        self, text: str, env: Environment
    ) -> tuple[list[dict[str, Any]], float]:
        """:meth:`translate` and :meth:`confidence` from one reading of the command."""
        tokens, log_probs, labels = self._read(text, env)
        clauses = check_clauses(expand(tokens, labels, env), env) if labels else []
        return clauses, _confidence(log_probs, labels)

    def _read(
        self, text: str, env: Environment | None = None
    ) -> tuple[list[Token], np.ndarray, list[int]]:
        """The tokens, the tagger's label log-probabilities and the decoded labels, of the text
        as :func:`nl2ltl.normalise.normalise` puts it (for ``env``, where it is known)."""
        import numpy as np

        from nl2ltl.lexicon import number_cues

        if not isinstance(text, str):
            raise TypeError(f"text must be a str, got {type(text).__name__}")
        text = normalise(text, env)  # "robot twelve", "15:00", "taks 3", ranges and sets ...
        tokens = tokenize(text)
        if not any(t.is_number for t in tokens):
            return tokens, np.zeros((0, 0)), []
        log_probs = np.asarray(self.tagger.log_probs(tokens, text))
        return tokens, log_probs, decode(log_probs, cues=number_cues(text, tokens))


def translate_with_confidence(
    translator: Translator, text: str, env: Environment
) -> tuple[list[dict[str, Any]], float | None]:
    """Any translator's clauses, with :meth:`TaggerTranslator.confidence` when it is a tagger
    translator (None for the others, which have no confidence), from one reading."""
    if isinstance(translator, TaggerTranslator):
        return translator.translate_with_confidence(text, env)
    return translator.translate(text, env), None


def _confidence(log_probs: np.ndarray, labels: list[int]) -> float:
    """The smallest probability of the chosen labels (1.0 when there are none)."""
    import numpy as np

    if not labels:
        return 1.0
    return float(np.exp(log_probs[np.arange(len(labels)), labels]).min())


@lru_cache(maxsize=1)
def _default() -> TaggerTranslator:
    return TaggerTranslator()


def get_translator(spec: str) -> Translator:
    """A translator by name: ``default``, ``rules``, ``tagger:PATH`` or ``hf:PATH``."""
    if spec == "default":
        return _default()
    if spec == "rules":
        from nl2ltl.rules import RuleTranslator

        return RuleTranslator()
    if spec.startswith("tagger:"):
        return TaggerTranslator(spec[len("tagger:") :])
    if spec.startswith(("encoder:", "mix:")):
        return TaggerTranslator(tagger=_tagger(spec))
    if spec.startswith("hf:"):
        from nl2ltl.hf import HFTranslator

        return HFTranslator(spec[len("hf:") :])
    raise ValueError(
        f"unknown translator {spec!r}: use default, rules, tagger:PATH, encoder:FOLDER, "
        "mix:A+B or hf:PATH"
    )


def _tagger(spec: str) -> Any:
    """The tagger of ``default``, ``tagger:PATH``, ``encoder:FOLDER`` or ``mix:A+B+...``."""
    from nl2ltl.model import TaggerMix, load_tagger

    if spec == "default":
        return _default().tagger
    if spec.startswith("tagger:"):
        return load_tagger(spec[len("tagger:") :])
    if spec.startswith("encoder:"):
        from nl2ltl.encoder import EncoderTagger

        return EncoderTagger(spec[len("encoder:") :])
    if spec.startswith("mix:"):
        parts = spec[len("mix:") :].split("+")
        if len(parts) < 2 or any(p.startswith("mix:") or not p for p in parts):
            raise ValueError(f"{spec!r}: mix needs two or more taggers joined by '+', no mixes")
        return TaggerMix([_tagger(p) for p in parts])
    raise ValueError(
        f"unknown tagger {spec!r} in a mix: use default, tagger:PATH or encoder:FOLDER"
    )


def translate(
    text: str, *, num_agents: int, num_tasks: int, num_depots: int
) -> list[dict[str, Any]]:
    """The clause objects of ``text`` for an environment of that size (the shipped model).

    The message is read as a whole (:func:`nl2ltl.discourse.read_message`): statements that
    are not hard rules give no clause, and later statements correct or withdraw earlier ones.

    Raises:
        UnknownIdError: a rule names a robot, task, depot or node the environment lacks; the
            message names the statement.
    """
    from nl2ltl.discourse import read_message

    env = Environment(num_agents=num_agents, num_tasks=num_tasks, num_depots=num_depots)
    reading = read_message(text, env, translator=_default())
    reading.raise_errors()
    return list(reading.clauses)
