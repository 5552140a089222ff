"""What kind of formula is this: clause family, temporal class, satisfiability, validity.

The temporal class is the smallest class of the Manna–Pnueli hierarchy, read on finite words from
the minimal DFA (non-empty prefixes only):

* ``safety``: a rejected prefix is never redeemed (every rejecting state is the dead sink);
* ``guarantee``: an accepted prefix stays accepted (every accepting state accepts everything after);
* ``safety-guarantee``: both (for example ``a`` or ``true``);
* ``obligation``: acceptance never changes inside a strongly connected component (a Boolean
  combination of safety and guarantee properties);
* ``reactivity``: everything else (for example ``G F a``, "the last step has a").
"""

from __future__ import annotations

from dataclasses import dataclass

from ltlshield.automaton import Automaton, Verdict, compile
from ltlshield.normal import simplify
from ltlshield.parse import as_formula
from ltlshield.syntax import Atom, Equiv, Formula, Globally, Not, Until, WeakUntil

__all__ = ["Classification", "classify", "equivalent", "family", "temporal_class"]

FAMILIES = ("safety", "precedence", "other")
CLASSES = ("safety-guarantee", "safety", "guarantee", "obligation", "reactivity")


@dataclass(frozen=True, slots=True)
class Classification:
    """The facts ``ltlshield check`` prints about one formula."""

    family: str
    temporal_class: str
    satisfiable: bool
    valid: bool
    states: int


def family(formula: str | Formula) -> str:
    """``safety`` for ``G !p`` (never-visit clauses), ``precedence`` for ``!b U a`` or ``!b W a``
    (a before b, with atoms a and b), ``other`` otherwise.

    >>> family("[] !visit(r3, n12)"), family("!done(t2) U done(t1)"), family("F a")
    ('safety', 'precedence', 'other')
    """
    f = simplify(as_formula(formula))
    if isinstance(f, Globally) and isinstance(f.arg, Not) and isinstance(f.arg.arg, Atom):
        return "safety"
    if (
        isinstance(f, Until | WeakUntil)
        and isinstance(f.left, Not)
        and isinstance(f.left.arg, Atom)
        and isinstance(f.right, Atom)
        and f.left.arg != f.right
    ):
        return "precedence"
    return "other"


def _after_first_step(dfa: Automaton) -> set[int]:
    seen: set[int] = set()
    stack = list(dfa.successors(dfa.initial))
    while stack:
        q = stack.pop()
        if q not in seen:
            seen.add(q)
            stack.extend(dfa.successors(q))
    return seen


def _sccs(dfa: Automaton, states: set[int]) -> list[set[int]]:
    """Tarjan's algorithm, iterative."""
    index: dict[int, int] = {}
    low: dict[int, int] = {}
    on_stack: set[int] = set()
    stack: list[int] = []
    out: list[set[int]] = []
    counter = 0
    for start in sorted(states):
        if start in index:
            continue
        work = [(start, iter(sorted(dfa.successors(start) & states)))]
        index[start] = low[start] = counter
        counter += 1
        stack.append(start)
        on_stack.add(start)
        while work:
            v, it = work[-1]
            advanced = False
            for w in it:
                if w not in index:
                    index[w] = low[w] = counter
                    counter += 1
                    stack.append(w)
                    on_stack.add(w)
                    work.append((w, iter(sorted(dfa.successors(w) & states))))
                    advanced = True
                    break
                if w in on_stack:
                    low[v] = min(low[v], index[w])
            if advanced:
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[v])
            if low[v] == index[v]:
                comp = set()
                while True:
                    w = stack.pop()
                    on_stack.discard(w)
                    comp.add(w)
                    if w == v:
                        break
                out.append(comp)
    return out


def temporal_class(dfa: Automaton) -> str:
    """The smallest finite-word Manna–Pnueli class of the automaton's language."""
    live = _after_first_step(dfa)
    is_safety = all(
        dfa.accepting[q] or dfa.verdict(q) is Verdict.PERMANENTLY_VIOLATED for q in live
    )
    is_guarantee = all(
        not dfa.accepting[q] or dfa.verdict(q) is Verdict.PERMANENTLY_SATISFIED for q in live
    )
    if is_safety and is_guarantee:
        return "safety-guarantee"
    if is_safety:
        return "safety"
    if is_guarantee:
        return "guarantee"
    if all(len({dfa.accepting[q] for q in comp}) == 1 for comp in _sccs(dfa, live)):
        return "obligation"
    return "reactivity"


def classify(formula: str | Formula | Automaton) -> Classification:
    """Family, temporal class, satisfiability, validity and automaton size of a formula."""
    dfa = formula if isinstance(formula, Automaton) else compile(formula)
    live = _after_first_step(dfa)
    return Classification(
        family=family(dfa.formula),
        temporal_class=temporal_class(dfa),
        satisfiable=any(dfa.accepting[q] for q in live),
        valid=all(dfa.accepting[q] for q in live),
        states=dfa.num_states,
    )


def equivalent(a: str | Formula, b: str | Formula) -> bool:
    """Whether two formulas have the same finite-trace language.

    >>> equivalent("!(a U b)", "!a R !b")
    True
    """
    return classify(Equiv(as_formula(a), as_formula(b))).valid
