"""From text to clauses through number roles: tokens, labels, constrained decoding, expansion.

The translator lifts every number out of the text and gives it a *role*: the robot or the
forbidden place of a safety rule, the predecessor or successor of a precedence rule, a task of a
chain, or none (a count, a time, an id in a sentence that states no constraint). A ``B-`` label
opens a new rule statement, an ``I-`` label continues it. Decoding is a Viterbi search over the
numbers that only admits label sequences forming complete statements (a safety statement has a
robot and a place, a precedence a predecessor and a successor, a chain two tasks; at most three
runs of one kind, the third only after "so must" or "the same goes for"; no list of
predecessors or successors across an ordering word; no turn across a bare "and"; the tasks
before a chain idiom a chain), so every output is a well-formed clause
list; :func:`expand` turns the statements into clauses in the paper's order.

>>> toks = tokenize("Robot R3 must avoid T12.")
>>> [t.text for t in toks]
['robot', 'r', '<num>', 'must', 'avoid', 't', '<num>', '.']
>>> [t.value for t in toks if t.is_number]
[3, 12]
"""

from __future__ import annotations

import functools
import itertools
import re
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from nl2ltl.schema import Environment, TranslationError, UnknownIdError

if TYPE_CHECKING:  # an annotation only: the corpus tokenizes and expands without numpy
    import numpy as np

__all__ = [
    "LABELS",
    "NO_CUES",
    "ROLES",
    "Cues",
    "Mention",
    "Token",
    "decode",
    "expand",
    "expand_statements",
    "labels_from_spans",
    "node_id",
    "tokenize",
]

#: Roles of a number, and the statement family each belongs to.
ROLES = ("robot", "task", "depot", "node", "pred", "succ", "chain")
_FAMILY = {
    "robot": "safety",
    "task": "safety",
    "depot": "safety",
    "node": "safety",
    "pred": "sequential",
    "succ": "sequential",
    "chain": "chain",
}
#: Label 0 is "none"; then B-role, I-role for each role in :data:`ROLES`.
LABELS = ("none", *(f"{bi}-{r}" for r in ROLES for bi in ("B", "I")))

_TOKEN = re.compile(r"\d+|[^\W\d_]+(?:'[^\W\d_]+)?|[^\w\s]", re.UNICODE)


@dataclass(frozen=True, slots=True)
class Token:
    """A token of a command: lower-cased text, character offsets, and its value if a number."""

    text: str
    start: int
    end: int
    value: int | None = None
    attached: bool = False  # a number glued to the letters before it ("R3", "T12")

    @property
    def is_number(self) -> bool:
        return self.value is not None


def tokenize(text: str) -> list[Token]:
    """Words, digit runs and punctuation, with offsets into ``text``."""
    out = []
    prev_end = -1
    prev_word = False
    for m in _TOKEN.finditer(text):
        s = m.group()
        if s.isdigit():
            out.append(
                Token("<num>", m.start(), m.end(), int(s), prev_word and prev_end == m.start())
            )
            prev_word = False
        else:
            out.append(Token(s.lower(), m.start(), m.end()))
            prev_word = s[0].isalpha()
        prev_end = m.end()
    return out


def labels_from_spans(tokens: Sequence[Token], spans: Sequence[dict[str, Any]]) -> list[int]:
    """Training labels for the number tokens, from a corpus row's ``spans``.

    The first number of each group (in text order) is ``B-``, the others ``I-``.
    """
    by_start = {s["start"]: s for s in spans}
    seen_groups: set[int] = set()
    out = []
    for t in tokens:
        if not t.is_number:
            continue
        span = by_start.get(t.start)
        if span is None or span["role"] == "none":
            out.append(0)
            continue
        role, group = span["role"], span["group"]
        bi = "I" if group in seen_groups else "B"
        seen_groups.add(group)
        out.append(LABELS.index(f"{bi}-{role}"))
    return out


_PLACE_ROLES = frozenset({"task", "depot", "node"})

# -- constrained decoding ------------------------------------------------------------------

# A decoder state: (family, a, b, last, runs): the family of the open statement ("" when none
# is open), two completeness flags, the kind of its last mention and how many runs of one kind
# its mentions have made so far. safety: a = has a robot, b = has a place, kinds robot and
# place; sequential: a = has a predecessor, b = has a successor, kinds pred and succ; chain: a =
# has one task, b = has two or more, one kind. A statement makes three runs at most: "robots 3
# and 4 ... depot 1" is two, "robot 0 must avoid task 1, and so must robot 5" three. A fourth
# opens a new statement, which is how "R10 is barred from D3 and R11 from D4" reads as two rules
# (the cross product of one statement would be four). What the words around a number say (its
# :class:`Cues`) narrow the moves further: a third run only after an ellipsis, and so on.
_State = tuple[str, bool, bool, str, int]
_START: _State = ("", False, False, "", 0)
_MAX_RUNS = 3


def _complete(state: _State) -> bool:
    family, a, b = state[:3]
    return family == "" or (a and b) if family != "chain" else b


def _kind(role: str) -> str:
    return "place" if role in _PLACE_ROLES else role


def _advance(state: _State, label: int) -> _State | None:
    """The state after ``label``, or None if the label is not allowed here."""
    if label == 0:
        return state
    bi, role = LABELS[label].split("-", 1)
    family, kind = _FAMILY[role], _kind(role)
    if bi == "B":
        if not _complete(state):
            return None
        state = (family, False, False, kind, 1)
    elif state[0] != family:
        return None
    _, a, b, last, runs = state
    if kind != last:
        if runs == _MAX_RUNS:
            return None
        runs += 1
    if family == "safety":
        return (family, a or role == "robot", b or role != "robot", kind, runs)
    if family == "sequential":
        return (family, a or role == "pred", b or role == "succ", kind, runs)
    return (family, True, a, kind, runs)  # chain: one task, then two or more


@dataclass(frozen=True, slots=True)
class Cues:
    """What the words around a number tell the decoder (:func:`nl2ltl.lexicon.number_cues`).

    Attributes:
        ellipsis_before: "and so must", "same for", "neither are" stand between it and the
            number before it: it may start a third run of mentions, extending a complete rule
            ("robot 0 must avoid task 1, and so must robot 5").
        order_word_before: an ordering word ("before", "until", "then"), not after an "and",
            "or" or comma, stands between it and the number before it: the two are not one list
            of predecessors or successors ("task 1 before task 3 and task 2 before task 4").
        chain_idiom_after: a chain idiom ("in that order", "one after the other") follows it,
            before any other number, or follows the written list it is in: it is a task of a
            chain ("T1, T3 and T45 one after the other").
        and_before: only "and" or "or" (with at most a task noun) stands between it and the
            number before it: the two are one list, so a statement does not turn from one kind
            of mention to the other there ("contingent on tasks 40 and 41").
        noun: the kind of id the noun right before it names ("robot", "task", "depot",
            "node"; "R3", "T12", "D2" too), or None: a number so named is that kind of id or
            none at all ("job 100" is never a robot or a depot).
    """

    ellipsis_before: bool = False
    order_word_before: bool = False
    chain_idiom_after: bool = False
    and_before: bool = False
    noun: str | None = None


#: The cues that constrain nothing (``decode`` without ``cues``).
NO_CUES = Cues(ellipsis_before=True)


#: The roles a number may take after a noun of each kind of id.
_NOUN_ROLES = {
    "robot": frozenset({"robot"}),
    "task": frozenset({"task", "pred", "succ", "chain"}),
    "depot": frozenset({"depot"}),
    "node": frozenset({"node"}),
}


@functools.cache
def _moves(state: _State, cues: Cues) -> tuple[tuple[int, _State], ...]:
    """The labels allowed after ``state`` at a number with ``cues``, with their new states."""
    out = []
    for label in range(len(LABELS)):
        new = _advance(state, label)
        if new is None or (cues.chain_idiom_after and not LABELS[label].endswith("-chain")):
            continue
        if cues.noun is not None and label and LABELS[label][2:] not in _NOUN_ROLES[cues.noun]:
            continue
        if LABELS[label].startswith("I-"):
            turns = new[4] > state[4]
            if turns and new[4] == _MAX_RUNS and not cues.ellipsis_before:
                continue
            if new[0] == "sequential" and not turns and cues.order_word_before:
                continue
            if turns and cues.and_before:
                continue
        out.append((label, new))
    return tuple(out)


def decode(log_probs: np.ndarray, *, cues: Sequence[Cues] | None = None) -> list[int]:
    """The most probable label sequence that forms complete statements (Viterbi).

    Args:
        log_probs: ``(numbers, len(LABELS))`` log-probabilities, one row per number token.
        cues: per number, what the words around it say (:func:`nl2ltl.lexicon.number_cues`);
            None: :data:`NO_CUES` for every number. Where the cues rule out every reading, they
            are dropped.
    """
    n = len(log_probs)
    if n == 0:
        return []
    if cues is not None and len(cues) != n:
        raise ValueError(f"cues has {len(cues)} entries for {n} numbers")
    beams: dict[_State, tuple[float, list[int]]] = {_START: (0.0, [])}
    for i in range(n):
        row = log_probs[i].tolist()
        here = NO_CUES if cues is None else cues[i]
        nxt: dict[_State, tuple[float, list[int]]] = {}
        for state, (score, path) in beams.items():
            for label, new in _moves(state, here):
                s = score + row[label]
                best = nxt.get(new)
                if best is None or s > best[0]:
                    nxt[new] = (s, [*path, label])
        beams = nxt
    finals = [(score, path) for state, (score, path) in beams.items() if _complete(state)]
    if not finals and cues is not None:  # the cues rule out every reading ("T5 in sequence")
        return decode(log_probs)
    return max(finals)[1] if finals else [0] * n


#: A number's ``(role, id)`` in a rule statement.
Mention = tuple[str, int]


def node_id(role: str, n: int, env: Environment) -> int:
    """The node of a place: depot d is node d, a raw node is itself, task t is node D + t.

    The id is checked as the kind of place it names: a depot id past the depots would be a
    task's node (depot 7 of three depots is task 4) and a task id past the tasks no node, so
    either is refused here, where the kind is still known, not after it is lost in the node id.

    Raises:
        UnknownIdError: the environment has no such depot, task or node.
    """
    limits = {"depot": env.num_depots, "task": env.num_tasks, "node": env.num_nodes}
    if role not in limits:
        raise ValueError(f"a place is a depot, a task or a node, not a {role!r}")
    if not 0 <= n < limits[role]:
        raise UnknownIdError(role, n, limits[role])
    return env.num_depots + n if role == "task" else n


def _sequential(a: int, b: int) -> dict[str, Any]:
    return {"type": "sequential", "predecessor_task_id": a, "successor_task_id": b}


def expand_statements(
    groups: Sequence[Sequence[Mention]], env: Environment
) -> list[dict[str, Any]]:
    """The clauses of rule statements given as ``(role, id)`` mentions in text order.

    The one definition of the paper's order, shared by the corpus (which computes its answers
    with it) and the translator. A safety group (robots and places) gives one clause per robot
    and place, robot-major; a sequential group (``pred`` and ``succ`` tasks) one per pred and
    succ, pred-major; a chain (``chain`` tasks) one per consecutive pair. The answer is the
    groups' clauses in order.

    Args:
        groups: per rule statement, its ``(role, id)`` mentions in order of mention; roles are
            those of :data:`ROLES`.
        env: the environment, for the node ids of depots and tasks.

    Returns:
        The clause objects of the paper's schema.

    Raises:
        UnknownIdError: a place names a depot, task or node the environment lacks
            (:func:`node_id`).
        TranslationError: a group mixes families, lacks a needed role, or is a one-task chain.
    """
    out: list[dict[str, Any]] = []
    for i, group in enumerate(groups):
        roles = {role for role, _ in group}
        ids = {role: [n for r, n in group if r == role] for role in roles}
        if roles and roles <= {"robot"} | _PLACE_ROLES:
            robots = ids.get("robot", [])
            places = [node_id(role, n, env) for role, n in group if role in _PLACE_ROLES]
            if not robots or not places:
                raise TranslationError(f"group {i}: a safety rule needs a robot and a place")
            out += [{"type": "safety", "agent_id": r, "node_id": p} for r in robots for p in places]
        elif roles and roles <= {"pred", "succ"}:
            preds, succs = ids.get("pred", []), ids.get("succ", [])
            if not preds or not succs:
                raise TranslationError(f"group {i}: a sequential rule needs a pred and a succ")
            out += [_sequential(a, b) for a in preds for b in succs]
        elif roles == {"chain"}:
            chain = ids["chain"]
            if len(chain) < 2:
                raise TranslationError(f"group {i}: a chain needs at least two tasks")
            out += [_sequential(a, b) for a, b in itertools.pairwise(chain)]
        else:
            raise TranslationError(f"group {i}: roles {sorted(roles)} do not form one rule")
    return out


def expand(tokens: Sequence[Token], labels: Sequence[int], env: Environment) -> list[dict]:
    """The clauses of labelled number tokens, in the paper's order (:func:`expand_statements`).

    The decoder only yields complete statements, so none is refused here. A repeated clause
    is dropped, as is a precedence of a task on itself.
    """
    numbers = [t for t in tokens if t.is_number]
    groups: list[list[Mention]] = []
    for tok, label in zip(numbers, labels, strict=True):
        if label == 0:
            continue
        bi, role = LABELS[label].split("-", 1)
        if bi == "B" or not groups:
            groups.append([])
        assert tok.value is not None
        groups[-1].append((role, tok.value))
    out: list[dict] = []
    seen: set[tuple] = set()
    for clause in expand_statements(groups, env):
        key = tuple(sorted(clause.items()))
        if key in seen or clause.get("predecessor_task_id", -1) == clause.get("successor_task_id"):
            continue
        seen.add(key)
        out.append(clause)
    return out
