"""ltlshield: temporal-logic rules, compiled to minimal automata, enforced by a runtime shield.

>>> from ltlshield import Shield, compile
>>> compile("G !visit(r3, n12)").num_states
3
>>> Shield(["G !visit(r3, n12)"]).allows("visit(r3, n12)")
False

The package gives what a user of the toolkit needs; the rest lives in its modules:
:mod:`ltlshield.syntax` (formula nodes), :mod:`ltlshield.normal` (normal forms),
:mod:`ltlshield.classify` (families, temporal classes, equivalence), :mod:`ltlshield.events`
(events and traces), :mod:`ltlshield.clauses` (clause objects and their ids),
:mod:`ltlshield.spec` (spec files), :mod:`ltlshield.results` (what a shield answers),
:mod:`ltlshield.errors` (every error), :mod:`ltlshield.printer`, :mod:`ltlshield.lookahead`
(searching a world model ahead of the shield), :mod:`ltlshield.gym` and
:mod:`ltlshield.pettingzoo`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ltlshield.lazy import lazy_package

if TYPE_CHECKING:  # what `from ltlshield import X` gives; imported on first use (below)
    from ltlshield.automaton import Automaton, Verdict, compile
    from ltlshield.classify import classify
    from ltlshield.clauses import Clause, Environment, SafetyClause, SequentialClause, done, visit
    from ltlshield.consistency import check_spec
    from ltlshield.errors import (
        ClauseError,
        FormulaSyntaxError,
        LTLShieldError,
        ShieldError,
        SpecError,
        UnknownAtomWarning,
    )
    from ltlshield.parse import parse
    from ltlshield.results import Decision, ShieldState
    from ltlshield.shield import Shield
    from ltlshield.spec import read_spec
    from ltlshield.syntax import Atom, Formula
    from ltlshield.vocabulary import Vocabulary

__version__ = "0.1.0"

__all__ = [
    "Atom",
    "Automaton",
    "Clause",
    "ClauseError",
    "Decision",
    "Environment",
    "Formula",
    "FormulaSyntaxError",
    "LTLShieldError",
    "SafetyClause",
    "SequentialClause",
    "Shield",
    "ShieldError",
    "ShieldState",
    "SpecError",
    "UnknownAtomWarning",
    "Verdict",
    "Vocabulary",
    "__version__",
    "check_spec",
    "classify",
    "compile",
    "done",
    "parse",
    "read_spec",
    "visit",
]

#: The module of each public name. ``import ltlshield`` loads none of them, so a command that
#: needs the parser alone does not pay for numpy or the shield.
_MODULE_OF = {
    "Automaton": "ltlshield.automaton",
    "Verdict": "ltlshield.automaton",
    "compile": "ltlshield.automaton",
    "classify": "ltlshield.classify",
    "Clause": "ltlshield.clauses",
    "Environment": "ltlshield.clauses",
    "SafetyClause": "ltlshield.clauses",
    "SequentialClause": "ltlshield.clauses",
    "done": "ltlshield.clauses",
    "visit": "ltlshield.clauses",
    "check_spec": "ltlshield.consistency",
    "ClauseError": "ltlshield.errors",
    "FormulaSyntaxError": "ltlshield.errors",
    "LTLShieldError": "ltlshield.errors",
    "ShieldError": "ltlshield.errors",
    "SpecError": "ltlshield.errors",
    "UnknownAtomWarning": "ltlshield.errors",
    "parse": "ltlshield.parse",
    "Decision": "ltlshield.results",
    "ShieldState": "ltlshield.results",
    "Shield": "ltlshield.shield",
    "read_spec": "ltlshield.spec",
    "Atom": "ltlshield.syntax",
    "Formula": "ltlshield.syntax",
    "Vocabulary": "ltlshield.vocabulary",
}

# `parse` and `classify` are functions named like their modules: they stay the functions
lazy_package(__name__, _MODULE_OF)
