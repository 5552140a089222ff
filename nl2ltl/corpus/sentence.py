"""A row's sentences: each rule statement in an idiom of the grammar, framed in the row's style,
with side remarks that state no constraint; and the distractors, sentences whose ids contradict
no rule of the row."""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from typing import Protocol, TypeVar

from nl2ltl.corpus._grammar import (
    ASIDES_AFTER,
    ASIDES_BEFORE,
    CHAIN,
    CONNECTORS,
    DISTRACTORS,
    END,
    FRAMES,
    JOINERS,
    LINKED,
    MIXERS,
    PRECEDENCE,
    REASONS,
    SAFETY,
    Phrase,
)
from nl2ltl.corpus.plan import Group
from nl2ltl.corpus.wording import (
    SLOT,
    Seg,
    Wording,
    capitalise,
    slot_keys,
    template_kind,
    uncapitalise,
)
from nl2ltl.tagging import Mention, node_id

__all__ = ["RowWriter"]

_EMPHASIS = re.compile(r"\b(never|not|must)\b")
_T = TypeVar("_T")
_T_co = TypeVar("_T_co", covariant=True)


class _Templated(Protocol[_T_co]):
    """An idiom with ``full`` templates for the ``styles`` it names, and ``brief`` ones."""

    @property
    def full(self) -> tuple[_T_co, ...]: ...

    @property
    def brief(self) -> tuple[_T_co, ...]: ...

    @property
    def styles(self) -> str: ...


class RowWriter(Wording):
    """Renders one row's sentences (on the words of :class:`~nl2ltl.corpus.wording.Wording`)."""

    # -- ids that state no constraint inside a rule ------------------------------------------

    def _extras(self, template: str, group: Group) -> dict[str, tuple[list[Mention], int]] | None:
        """Ids for the ``{xR}`` / ``{xP}`` / ``{xT}`` slots of a template, or None if none fit."""
        keys = sorted({m.group(1) for m in SLOT.finditer(template) if m.group(1)[0] == "x"})
        out: dict[str, tuple[list[Mention], int]] = {}
        for key in keys:
            for _ in range(20):
                mention = self._extra(key, group)
                if mention is not None:
                    out[key] = ([mention], -1)
                    break
            else:
                return None
        return out

    def _extra(self, key: str, group: Group) -> Mention | None:
        """One draw of an id that makes the template's side remark true under the plan."""
        rng, env, plan = self.rng, self.env, self.plan
        if group.family != "safety":  # "task 6 can be done any time": no rule orders it
            t = rng.randrange(env.num_tasks)
            return ("task", t) if t not in plan.ordered() else None
        robots = [n for _, n in group.first]
        nodes = {node_id(role, n, env) for role, n in group.second}
        if key == "xR":  # "robot 11 is allowed at depot 2, but robot 12 is not"
            r = rng.randrange(env.num_agents)
            free = r not in robots and all((r, v) not in plan.banned for v in nodes)
            return ("robot", r) if free else None
        kind = "task"  # xT: "let bot 8 do task 4, but keep it away from task 5"
        if key == "xP":  # "robot 9 is fine at depot 2 but must stay out of depot 3"
            kind = group.second[0][0] if group.second[0][0] in ("task", "depot") else "depot"
            if rng.random() < 0.3:
                kind = "depot" if kind == "task" else "task"
        n = rng.randrange(env.num_tasks if kind == "task" else env.num_depots)
        v = node_id(kind, n, env)
        free = v not in nodes and all((r, v) not in plan.banned for r in robots)
        return (kind, n) if free else None

    def _bare(self, template: str, group: Group) -> set[str]:
        """The precedence slots written as bare numbers ("nobody starts 12 before 11 is done")."""
        if group.family != "sequential" or self.code == "b" or self.rng.random() >= 0.12:
            return set()
        keys = [k for k in slot_keys(template) if k in ("A", "B")]
        return set(keys) if self.rng.random() < 0.3 else {keys[-1]}

    # -- rules -----------------------------------------------------------------------------

    def _templates(self, idiom: _Templated[_T]) -> tuple[_T, ...]:
        """The idiom's templates of the row's style: ``brief`` for brief rows, else ``full``."""
        return idiom.brief if self.code == "b" else idiom.full

    def _usable(self, idiom: _Templated[object]) -> bool:
        """Whether the idiom has templates of the row's style (brief, or full it allows)."""
        return bool(self._templates(idiom)) and (self.code == "b" or self.code in idiom.styles)

    def core(self, group: Group, mode: str) -> tuple[list[Seg], str, bool]:
        """A rule statement without frame: its segments, template kind, and whether reasoned."""
        index = self.next_group
        self.next_group += 1
        if group.family == "chain":
            chains = [c for c in CHAIN if self._usable(c) and c.min_len <= len(group.first)]
            chain = self.pick(chains, mode=mode)
            form = self.rng.choice(self._templates(chain))
            segs = self._chain(form, group.first, index)
            kind = template_kind(form.prefix) if form.prefix else "decl"  # "T3, then T7": no verb
            return [s for s in segs if s != ""], kind, chain.reasoned
        table = SAFETY if group.family == "safety" else PRECEDENCE
        idioms = [
            i
            for i in table
            if self._usable(i)
            and not (i.hard_only and self.level == "simple")  # simple rows: rule numbers only
        ]
        if group.family == "safety":
            slots: dict[str, tuple[Sequence[Mention], int]] = {
                "R": (group.first, index),
                "P": (group.second, index),
            }
        else:
            slots = {"A": (group.first, index), "B": (group.second, index)}
        while True:  # an idiom with side ids that no id fits is dropped (safe ones always fit)
            rule = self._choose(idioms, mode)
            template = self.rng.choice(self._templates(rule))
            extras = self._extras(template, group)
            if extras is not None:
                break
            idioms = [i for i in idioms if i is not rule]
        self._note(rule)
        bare = self._bare(template, group)
        segs = self._fill(template, {**slots, **extras}, bare)
        return segs, template_kind(template), rule.reasoned

    def linked_core(
        self, groups: Sequence[Group], modes: Sequence[str]
    ) -> tuple[list[Seg], str, bool] | None:
        """A linked pair in one idiom of :data:`LINKED` (half the time), or None."""
        if self.rng.random() < 0.5:
            return None
        mode = next((m for m in ("require", "allow") if m in modes), "never")
        idioms = [i for i in LINKED if self._usable(i)]
        if not self._allowed(idioms, mode):
            return None
        rule = self.pick(idioms, mode=mode)
        template = self.rng.choice(self._templates(rule))
        first, second = groups
        index = self.next_group
        self.next_group += 2
        slots = {
            "A1": (first.first, index),
            "B1": (first.second, index),
            "A2": (second.first, index + 1),
            "B2": (second.second, index + 1),
        }
        return self._fill(template, slots), template_kind(template), rule.reasoned

    def rule_sentence(
        self, groups: Sequence[Group], modes: Sequence[str], first: bool, mix: bool = False
    ) -> list[Seg]:
        """One sentence stating one or two groups, framed in the row's style.

        With ``mix`` (one group, hard rows), a distractor clause joins the rule in the sentence
        ("robot 4 may visit depot 1, but robot 7 must avoid task 3") and no frame is used.
        """
        linked = None
        if len(groups) == 2 and groups[1].link:
            linked = self.linked_core(groups, modes)
        if linked is not None:
            segs, kind, reasoned = linked
        else:
            cores = [self.core(g, m) for g, m in zip(groups, modes, strict=True)]
            segs, kind, reasoned = cores[0]
            if len(cores) == 2:
                joiner = self.pick([j for j in JOINERS if self.code in j.styles])
                a, b = joiner.text.split("{a}")[1].split("{b}")
                segs = [*segs, a, *cores[1][0], *b]
                reasoned = reasoned or cores[1][2]
        if self.level == "hard" and self.rng.random() < 0.2:
            segs = [*segs, *self.numbers(self.pick(ASIDES_AFTER).text)]
        clause = self._distractor_clause() if mix and not reasoned else None
        colon = any(isinstance(s, str) and ":" in s for s in segs)
        frames = [
            f
            for f in self._allowed(FRAMES[self.style])
            if f.accepts in ("any", kind)
            and f.id not in self.idioms  # a frame once per row
            and not (colon and ":" in f.text)
            and not (first and f.id == "frame.casual.oh_and")
        ]
        need_reason = self.style == "explanatory" and first and not reasoned
        framed = self.rng.random() < (0.2 if self.style == "brief" else 0.55)
        if clause is not None:
            out = capitalise([*self._mix(segs, *clause), END[self.style]])
        elif frames and not reasoned and (need_reason or framed):
            frame = self.pick(frames)
            out = self._frame(frame.text, segs, groups[0].family)
        else:
            prefix: list[Seg] = []
            if not first and self.rng.random() < 0.4:
                connectors = [c for c in CONNECTORS if self.code in c.styles]
                if connectors:
                    prefix = [self.pick(connectors).text]
            if not prefix and self.level == "hard" and self.rng.random() < 0.1:
                prefix = self.numbers(self.pick(ASIDES_BEFORE).text)
            out = capitalise([*prefix, *segs, END[self.style]])
        if self.style == "urgent":
            if self.rng.random() < 0.1:
                out = [s.upper() if isinstance(s, str) else s for s in out]
            elif self.rng.random() < 0.5:
                out = [
                    _EMPHASIS.sub(lambda m: m.group(1).upper(), s) if isinstance(s, str) else s
                    for s in out
                ]
        return out

    def _mix(self, rule: list[Seg], clause: list[Seg], contrast: bool) -> list[Seg]:
        """A rule and a distractor clause in one sentence, by a phrase of :data:`MIXERS`."""
        contrast &= not any(isinstance(s, str) and re.search(r"\bbut\b", s) for s in rule)
        mixers = [m for m in MIXERS if self.code in m.styles and (contrast or m.accepts == "any")]
        mixer = self.pick(mixers)
        out: list[Seg] = []
        for piece in re.split(r"(\{[sd]\})", mixer.text):
            if piece == "{s}":
                out += rule
            elif piece == "{d}":
                out += clause if not out else uncapitalise(clause)
            elif piece:
                out.append(piece)
        return out

    def _frame(self, text: str, segs: list[Seg], family: str) -> list[Seg]:
        out: list[Seg] = []
        for piece in re.split(r"(\{[sSr]\})", text):
            if piece == "{s}":
                out += segs
            elif piece == "{S}":
                out += capitalise(segs)
            elif piece == "{r}":
                reasons = REASONS["safety" if family == "safety" else "order"]
                if self.level != "hard":
                    reasons = tuple(r for r in reasons if "{" not in r.text)
                out += self.numbers(self.rng.choice(reasons).text)
            elif piece:
                out.append(piece)
        return capitalise(out)

    # -- distractors -----------------------------------------------------------------------

    def distractor(self, mode: str = "") -> list[Seg] | None:
        """A sentence that states no constraint, with ids that contradict no rule; or None."""
        _, segs = self._distractor(mode)
        return None if segs is None else capitalise(segs)

    def _distractor_clause(self) -> tuple[list[Seg], bool] | None:
        """A distractor without its full stop, and whether it can contrast with a rule; or None.

        It can when it speaks of ids a rule could have named (a permission, a lifted ban ...).
        """
        for _ in range(10):
            phrase, segs = self._distractor()
            if segs is not None:
                last = segs[-1]
                assert isinstance(last, str) and last.endswith(".")
                segs = [*segs[:-1], last[:-1]] if last != "." else segs[:-1]
                return segs, bool(phrase.check)
        return None

    def _distractor(self, mode: str = "") -> tuple[Phrase, list[Seg] | None]:
        # no repeated fact
        fresh = [d for d in DISTRACTORS if d.text not in self.distractors]
        phrase = self.pick(fresh, mode=mode)
        self.distractors.add(phrase.text)
        for _ in range(20):
            ids = self._draw_ids()
            if self._consistent(phrase.check, ids):
                return phrase, self.numbers(phrase.text, ids)
        return phrase, None

    def _draw_ids(self) -> dict[str, Mention]:
        rng, env = self.rng, self.env
        task, depot = (
            ("task", rng.randrange(env.num_tasks)),
            ("depot", rng.randrange(env.num_depots)),
        )
        return {
            "r": ("robot", rng.randrange(env.num_agents)),
            "t": task,
            "t2": ("task", rng.randrange(env.num_tasks)),
            "d": depot,
            "p": ("task", rng.randrange(env.num_tasks)) if rng.random() < 0.7 else depot,
        }

    def _consistent(self, check: str, ids: Mapping[str, Mention]) -> bool:
        """Whether a distractor on these ids contradicts none of the row's rules."""
        env, plan = self.env, self.plan
        robot = ids["r"][1]
        if check == "pair":
            return all((robot, node_id(*ids[k], env)) not in plan.banned for k in ("p", "d", "t"))
        t, t2 = ids["t"][1], ids["t2"][1]
        if check == "free":
            return t != t2 and not plan.reaches(t, t2) and not plan.reaches(t2, t)
        if check == "idle":
            return t not in plan.ordered() and (robot, node_id("task", t, env)) not in plan.banned
        return True
