"""The kinds of an operator's message that the rule idioms do not write: number words, times of
day, sets with an exception, relative clauses and "only then" in orders, passives, statements
that state no rule, and corrections and withdrawals.

Each kind is drawn as a :class:`Unit`: one or more sentences next to each other, the rule
statements they leave once the message is read (``final``, the answer's), and what the tagger
reads of them after the message reading (:mod:`nl2ltl.discourse`) and the normalisation
(:mod:`nl2ltl.normalise`) (``tagged``): a corrected rule is read in its corrected form, a
statement set aside is not read, "robot twelve" is read as "robot 12", "robots 0 to 5 except 2"
as the robots it keeps, "task 8 precedes task 9, which precedes task 10" as two statements. The
two differ only for a reversal ("I had them backwards"), which the message reading applies
after the tagger has read the statement as written.

The numbers of a unit are written with role "none" in the row's spans, since a surface number
may stand for several ids ("robots 0 to 5") or for none of them (a corrected id); a row's
``meta["tagged"]`` gives what the tagger is to read instead.

Every kind has train idioms and held-out ones (:data:`KINDS`, in :mod:`nl2ltl.corpus._kinds`;
``marker`` set): a held-out idiom never occurs in a train row, and its marker is a string no
train row holds.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

from nl2ltl.corpus._kinds import HARD_WEIGHTS, KINDS, ORDER, SAFETY, SIMPLE_KINDS, MessageIdiom
from nl2ltl.corpus.plan import Plan
from nl2ltl.corpus.wording import Num, Seg, Wording, capitalise
from nl2ltl.tagging import Mention, node_id

__all__ = [
    "KINDS",
    "SIMPLE_KINDS",
    "MessageIdiom",
    "Unit",
    "draw_unit",
    "entries",
    "number_in_words",
]


@dataclass(frozen=True, slots=True)
class Unit:
    """Sentences of one kind, next to each other in the row.

    Attributes:
        sentences: each sentence's segments (with its end).
        tagged: the rule statements the tagger reads of them, in text order.
        final: the rule statements of the answer, in text order.
        kind: the kind's name.
    """

    sentences: tuple[tuple[Seg, ...], ...]
    tagged: tuple[tuple[Mention, ...], ...]
    final: tuple[tuple[Mention, ...], ...]
    kind: str = ""
    reversed_: tuple[bool, ...] = field(default=())


_ONES = (
    *("zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine"),
    *("ten", "eleven", "twelve", "thirteen", "fourteen", "fifteen", "sixteen"),
    *("seventeen", "eighteen", "nineteen"),
)
_TENS = ["_", "_", "twenty", "thirty", "forty", "fifty", "sixty", "seventy", "eighty", "ninety"]
_NOUN = {"robot": "robot", "task": "task", "depot": "depot"}
_PLURAL_NOUNS = {"robot": ("robots", "units", "bots"), "task": ("tasks",)}
_SLOT = re.compile(r"\{([A-Za-z0-9:]+)\}")


def number_in_words(n: int) -> str:
    """``n`` (0..99) in English words: ``twelve``, ``forty-two``, ``thirty``."""
    if not 0 <= n <= 99:
        raise ValueError(f"number_in_words takes 0..99, got {n}")
    if n < 20:
        return _ONES[n]
    tens, ones = divmod(n, 10)
    return _TENS[tens] + (f"-{_ONES[ones]}" if ones else "")


class _Drawer:
    """The draws of one unit, on a row's wording and plan."""

    def __init__(self, w: Wording, plan: Plan, mode: str) -> None:
        self.w, self.plan, self.env, self.rng = w, plan, w.env, w.rng
        self.mode = mode

    # -- ids -----------------------------------------------------------------------------------

    def say(self, mentions: Sequence[Mention], *, words: bool = False) -> list[Seg]:
        """A list of ids as the row writes them (role none), or each id in words."""
        if words:
            parts: list[list[Seg]] = [
                [f"{_NOUN[_kind(role)]} {number_in_words(n)}"] for role, n in mentions
            ]
            return self.w._join(parts, "and")
        return self.w._list(mentions, -1)

    def place(
        self, *, avoid: frozenset[int] = frozenset(), kinds=("task", "depot")
    ) -> Mention | None:
        kind = self.rng.choice(kinds)
        limit = self.env.num_tasks if kind == "task" else self.env.num_depots
        n = self.rng.randrange(limit)
        return None if node_id(kind, n, self.env) in avoid else (kind, n)

    def safety(self, robots: Sequence[int], places: Sequence[Mention]) -> bool:
        """Claim a safety statement in the plan; False when a clause repeats."""
        pairs = {(r, node_id(k, n, self.env)) for r in robots for k, n in places}
        if pairs & self.plan.banned or len(pairs) != len(robots) * len(places):
            return False
        self.plan.banned |= pairs
        return True

    def order(self, pairs: Sequence[tuple[int, int]]) -> bool:
        """Claim precedences in the plan; False when one repeats or closes a cycle."""
        added: list[tuple[int, int]] = []
        for a, b in pairs:
            if a == b or b in self.plan.after.get(a, ()) or self.plan.reaches(b, a):
                for x, y in added:
                    self.plan.after[x].discard(y)
                return False
            self.plan.after.setdefault(a, set()).add(b)
            added.append((a, b))
        return True

    def free_pair(self) -> tuple[int, Mention] | None:
        """A robot and a place no rule of the row bans it from."""
        r = self.rng.randrange(self.env.num_agents)
        p = self.place()
        if p is None or (r, node_id(*p, self.env)) in self.plan.banned:
            return None
        return r, p

    def fill(self, template: str, slots: dict[str, list[Seg]]) -> list[Seg]:
        out: list[Seg] = []
        pos = 0
        for m in _SLOT.finditer(template):
            out.append(template[pos : m.start()])
            out += slots[m.group(1)]
            pos = m.end()
        out.append(template[pos:])
        return [s for s in out if s != ""]

    def time(self) -> list[Seg]:
        hour, minute = self.rng.randrange(6, 23), self.rng.randrange(0, 60, 5)
        return [Num(f"{hour:02d}"), ":", Num(f"{minute:02d}")]

    def block(self, segs: list[Seg]) -> tuple[tuple[Seg, ...], ...]:
        """The unit's sentences as one block of segments, capitalised."""
        return (tuple(capitalise([x for x in segs if x != ""])),)

    # -- a plain rule, for the kinds that wrap one ------------------------------------------

    def rule(self) -> tuple[str, list[Mention], dict[str, list[Seg]]] | None:
        """A one-robot one-place safety statement claimed in the plan: template, mentions, slots."""
        got = self.free_pair()
        if got is None or not self.safety([got[0]], [got[1]]):
            return None
        r, p = got
        mentions = [("robot", r), p]
        return (
            self.rng.choice(SAFETY),
            mentions,
            {"R": self.say([("robot", r)]), "P": self.say([p])},
        )

    # -- the kinds ------------------------------------------------------------------------------

    def number_words(self, idiom: MessageIdiom) -> Unit | None:
        env, rng = self.env, self.rng
        tens = idiom.marker is not None
        template = rng.choice(idiom.templates)
        pick = (
            (lambda lim: rng.randrange(21, lim))
            if tens
            else (lambda lim: rng.randrange(min(lim, 20)))
        )
        if "{R}" in template:
            kind = rng.choice(("task", "depot")) if not tens else "task"
            limit = env.num_tasks if kind == "task" else env.num_depots
            r_limit = env.num_agents
            if tens and limit <= 21:
                return None
            n = pick(limit)
            r = rng.randrange(min(r_limit, 20)) if not tens or r_limit <= 21 else pick(r_limit)
            if tens and n % 10 == 0:
                return None
            if not self.safety([r], [(kind, n)]):
                return None
            tagged = list(_tagged_order(template, [("robot", r), (kind, n)]))
            segs = self.fill(
                template + ".",
                {"R": self.say([("robot", r)], words=True), "P": self.say([(kind, n)], words=True)},
            )
            return Unit(self.block(capitalise(segs)), (tuple(tagged),), (tuple(tagged),))
        if tens and env.num_tasks <= 22:
            return None
        a, b = pick(env.num_tasks), pick(env.num_tasks)
        if tens and (a % 10 == 0 or b % 10 == 0):
            return None
        if not self.order([(a, b)]):
            return None
        first_a = template.index("{A}") < template.index("{B}")
        tagged = [("pred", a), ("succ", b)] if first_a else [("succ", b), ("pred", a)]
        segs = self.fill(
            template + ".",
            {"A": self.say([("task", a)], words=True), "B": self.say([("task", b)], words=True)},
        )
        return Unit(self.block(capitalise(segs)), (tuple(tagged),), (tuple(tagged),))

    def times(self, idiom: MessageIdiom) -> Unit | None:
        got = self.rule()
        if got is None:
            return None
        template, mentions, slots = got
        rule = self.fill(template, slots)
        text = self.rng.choice(idiom.templates)
        k = self.rng.randrange(self.env.num_tasks)
        segs = self.fill(
            text,
            {
                "rule": rule,
                "Rule": capitalise(rule),
                "time": self.time(),
                "k": [Num(str(k))],
                "k2": [Num(str(self.rng.randrange(10, 90, 5)))],
            },
        )
        tagged = _tagged_order(template, mentions)
        return Unit(self.block(capitalise(segs)), (tagged,), (tagged,))

    def exceptions(self, idiom: MessageIdiom) -> Unit | None:
        env, rng = self.env, self.rng
        text = rng.choice(idiom.templates)
        p = self.place()
        if p is None:
            return None
        if "{LO}" in text:
            span = rng.randint(2, 4 if self.w.level == "simple" else 5)
            lo = rng.randrange(env.num_agents - span)
            hi = lo + span
            x = rng.randrange(lo + 1, hi)
            robots = [r for r in range(lo, hi + 1) if r != x]
            if self.w.level == "simple" and len(robots) > 2:
                return None
        else:
            if env.num_agents > 16 or self.w.level == "simple":
                return None
            x = rng.randrange(env.num_agents)
            robots = [r for r in range(env.num_agents) if r != x]
        if not self.safety(robots, [p]):
            return None
        noun = rng.choice(_PLURAL_NOUNS["robot"])
        segs = self.fill(
            text,
            {
                "N": [noun],
                "LO": [Num(str(lo))] if "{LO}" in text else [],
                "HI": [Num(str(hi))] if "{LO}" in text else [],
                "X": [Num(str(x))],
                "P": self.say([p]),
            },
        )
        tagged = (*(("robot", r) for r in robots), p)
        return Unit(self.block(capitalise(segs)), (tagged,), (tagged,))

    def relative(self, idiom: MessageIdiom) -> Unit | None:
        a, b, c = self.rng.sample(range(self.env.num_tasks), 3)
        if not self.order([(a, b), (b, c)]):
            return None
        text = self.rng.choice(idiom.templates)
        segs = self.fill(
            text, {k: self.say([("task", v)]) for k, v in (("A", a), ("B", b), ("C", c))}
        )
        if text.startswith("{C}"):  # "C waits for B, which waits for A"
            tagged = ((("succ", c), ("pred", b)), (("succ", b), ("pred", a)))
        else:
            tagged = ((("pred", a), ("succ", b)), (("pred", b), ("succ", c)))
        return Unit(self.block(capitalise(segs)), tagged, tagged)

    def only_then(self, idiom: MessageIdiom) -> Unit | None:
        a, b = self.rng.sample(range(self.env.num_tasks), 2)
        if not self.order([(a, b)]):
            return None
        segs = self.fill(
            self.rng.choice(idiom.templates),
            {"A": self.say([("task", a)]), "B": self.say([("task", b)])},
        )
        tagged = (("pred", a), ("succ", b))
        return Unit(self.block(capitalise(segs)), (tagged,), (tagged,))

    def passive(self, idiom: MessageIdiom) -> Unit | None:
        text = self.rng.choice(idiom.templates)
        if "{R}" in text:
            got = self.free_pair()
            if got is None or not self.safety([got[0]], [got[1]]):
                return None
            r, p = got
            segs = self.fill(text, {"P": self.say([p]), "R": self.say([("robot", r)])})
            tagged: tuple[Mention, ...] = (p, ("robot", r))
        else:
            a, b = self.rng.sample(range(self.env.num_tasks), 2)
            if not self.order([(a, b)]):
                return None
            segs = self.fill(text, {"A": self.say([("task", a)]), "B": self.say([("task", b)])})
            tagged = (("succ", b), ("pred", a))
        return Unit(self.block(capitalise(segs)), (tagged,), (tagged,))

    def not_a_rule(self, idiom: MessageIdiom) -> Unit | None:
        """A statement that states no rule, beside a rule half the time."""
        env, rng = self.env, self.rng
        r = rng.randrange(env.num_agents)
        t, t2 = rng.sample(range(env.num_tasks), 2)
        d = rng.randrange(env.num_depots)
        p = ("task", t) if rng.random() < 0.6 else ("depot", d)
        slots = {
            "r": self.say([("robot", r)]),
            "p": self.say([p]),
            "d": self.say([("depot", d)]),
            "t": self.say([("task", t)]),
            "t2": self.say([("task", t2)]),
            "time": self.time(),
            "time2": self.time(),
        }
        aside = capitalise(self.fill(rng.choice(idiom.templates), slots))
        if rng.random() < 0.5:
            return Unit(self.block(aside), (), ())
        got = self.rule()
        if got is None:
            return None
        template, mentions, rslots = got
        rule = [*capitalise(self.fill(template, rslots)), "."]
        tagged = _tagged_order(template, mentions)
        sentences = self.block([*rule, " ", *aside] if rng.random() < 0.5 else [*aside, " ", *rule])
        return Unit(sentences, (tagged,), (tagged,))

    def replace(self, idiom: MessageIdiom) -> Unit | None:
        got = self.free_pair()
        if got is None:
            return None
        r, p = got
        if self.rng.random() < 0.5:  # the place is corrected
            w = self.place(avoid=frozenset({node_id(*p, self.env)}), kinds=(p[0],))
            if w is None:
                return None
            written, new, old = [("robot", r), w], p, w
        else:
            w_r = self.rng.randrange(self.env.num_agents)
            if w_r == r:
                return None
            written, new, old = [("robot", w_r), p], ("robot", r), ("robot", w_r)
        if not self.safety([r], [p]):
            return None
        template = self.rng.choice(SAFETY)
        rule = self.fill(template, {"R": self.say([written[0]]), "P": self.say([written[1]])})
        text = self.rng.choice(idiom.templates)
        segs = self.fill(
            text, {"Rule:W": capitalise(rule), "new": self.say([new]), "W": self.say([old])}
        )
        tagged = _tagged_order(template, [("robot", r), p])
        return Unit(self.block(segs), (tagged,), (tagged,))

    def reverse(self, idiom: MessageIdiom) -> Unit | None:
        a, b = self.rng.sample(range(self.env.num_tasks), 2)
        if not self.order([(a, b)]):
            return None
        template = self.rng.choice(ORDER)  # written the wrong way: b before a
        order = self.fill(template, {"A": self.say([("task", b)]), "B": self.say([("task", a)])})
        segs = self.fill(self.rng.choice(idiom.templates), {"Order": capitalise(order)})
        first_a = template.index("{A}") < template.index("{B}")
        tagged = (("pred", b), ("succ", a)) if first_a else (("succ", a), ("pred", b))
        final = (("pred", a), ("succ", b)) if first_a else (("succ", b), ("pred", a))
        return Unit(self.block(segs), (tagged,), (final,), reversed_=(True,))

    def cancel(self, idiom: MessageIdiom) -> Unit | None:
        got = self.free_pair()
        if got is None:
            return None
        r, p = got
        template = self.rng.choice(SAFETY)
        rule = self.fill(template, {"R": self.say([("robot", r)]), "P": self.say([p])})
        segs = self.fill(
            self.rng.choice(idiom.templates),
            {"Rule": capitalise(rule), "r": self.say([("robot", r)])},
        )
        return Unit(self.block(segs), (), ())

    def widen(self, idiom: MessageIdiom) -> Unit | None:
        got = self.free_pair()
        if got is None:
            return None
        r, p = got
        r2 = self.rng.randrange(r + 1, self.env.num_agents) if r + 1 < self.env.num_agents else -1
        if r2 < 0 or not self.safety([r, r2], [p]):
            return None
        template = self.rng.choice(SAFETY[:2])
        rule = self.fill(template, {"R": self.say([("robot", r)]), "P": self.say([p])})
        segs = self.fill(
            self.rng.choice(idiom.templates),
            {"Rule": capitalise(rule), "new": capitalise(self.say([("robot", r2)]))},
        )
        tagged = (("robot", r), ("robot", r2), p)
        return Unit(self.block(segs), (tagged,), (tagged,))

    def narrow(self, idiom: MessageIdiom) -> Unit | None:
        env, rng = self.env, self.rng
        robots = sorted(rng.sample(range(env.num_agents), rng.randint(2, 3)))
        gone = rng.choice(robots)
        keep = [x for x in robots if x != gone]
        p = self.place()
        if p is None or not self.safety(keep, [p]):
            return None
        template = rng.choice(SAFETY[:2])
        rule = self.fill(
            template, {"R": self.say([("robot", x) for x in robots]), "P": self.say([p])}
        )
        segs = self.fill(
            rng.choice(idiom.templates),
            {"Rule": capitalise(rule), "gone": self.say([("robot", gone)])},
        )
        tagged = (*(("robot", x) for x in keep), p)
        return Unit(self.block(segs), (tagged,), (tagged,))


def _kind(role: str) -> str:
    return {"robot": "robot", "depot": "depot"}.get(role, "task")


def _tagged_order(template: str, mentions: Sequence[Mention]) -> tuple[Mention, ...]:
    """A safety statement's mentions in the order its template writes them."""
    robot, place = mentions
    return (robot, place) if template.index("{R}") < template.index("{P}") else (place, robot)


def draw_unit(w: Wording, plan: Plan, *, mode: str = "") -> Unit | None:
    """One unit of a kind the row's level allows, claimed in ``plan``; None when none fits.

    Args:
        w: the row's wording (random stream, environment, level, held-out policy).
        plan: the row's plan; the unit's clauses are claimed in it, so no clause repeats and
            no precedence closes a cycle.
        mode: the held-out policy for this unit ("require", "allow", "never"; default the row's).
    """
    rng = w.rng
    table = [(k, 1.0) for k in SIMPLE_KINDS] if w.level == "simple" else list(HARD_WEIGHTS)
    for _ in range(10):
        kind = rng.choices([k for k, _ in table], weights=[x for _, x in table])[0]
        idiom = w._choose(KINDS[kind], mode)
        draw: Callable[[MessageIdiom], Unit | None] = getattr(_Drawer(w, plan, mode), kind)
        unit = draw(idiom)
        if unit is not None:
            w._note(idiom)
            return Unit(
                unit.sentences,
                unit.tagged,
                unit.final,
                kind,
                unit.reversed_ or (False,) * len(unit.tagged),
            )
    return None


def entries() -> list[MessageIdiom]:
    """Every idiom of every kind."""
    return [i for idioms in KINDS.values() for i in idioms]
