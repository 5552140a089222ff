"""ltlshield: temporal-logic rules, compiled to minimal automata, enforced by a runtime shield.

>>> from ltlshield import Shield, compile
>>> compile("G !visit(r3, n12)").num_states
3
>>> Shield(["G !visit(r3, n12)"]).allows("visit(r3, n12)")
False
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # what `from ltlshield import X` gives; imported on first use (below)
    from ltlshield.automaton import (
        Automaton,
        Edge,
        Verdict,
        compile,
    )
    from ltlshield.classify import (
        Classification,
        classify,
        equivalent,
        family,
        temporal_class,
    )
    from ltlshield.clauses import (
        Clause,
        Environment,
        SafetyClause,
        SequentialClause,
        clause_from_dict,
        clause_from_formula,
        done,
        enforced_precedence,
        visit,
    )
    from ltlshield.consistency import (
        SpecCheck,
        check_spec,
    )
    from ltlshield.errors import (
        AutomatonTooLargeError,
        ClauseError,
        FormulaSyntaxError,
        FormulaTooDeepError,
        LTLShieldError,
        ShieldError,
        SpecError,
        SpecTooLargeError,
        TraceError,
        UnknownAtomWarning,
        UnknownClauseError,
    )
    from ltlshield.events import (
        as_event,
        parse_event,
        parse_trace,
    )
    from ltlshield.normal import (
        canonical,
        canonical_set,
        canonical_text,
        conjunction,
        nnf,
        simplify,
    )
    from ltlshield.parse import (
        as_formula,
        parse,
        parse_atom,
    )
    from ltlshield.printer import (
        to_string,
    )
    from ltlshield.shield import (
        Decision,
        EventBatch,
        Shield,
        Snapshot,
        StepResult,
    )
    from ltlshield.spec import (
        SpecEntry,
        environment_line,
        format_spec,
        load_spec,
        load_spec_environment,
        parse_spec,
        read_spec_text,
        spec_environment,
    )
    from ltlshield.syntax import (
        FALSE,
        TRUE,
        And,
        Atom,
        Const,
        Equiv,
        Finally,
        Formula,
        Globally,
        Implies,
        Next,
        Not,
        Or,
        Release,
        StrongNext,
        StrongRelease,
        Until,
        WeakUntil,
        Xor,
    )
    from ltlshield.vocabulary import (
        Vocabulary,
    )

__version__ = "0.1.0"

__all__ = [
    "FALSE",
    "TRUE",
    "And",
    "Atom",
    "Automaton",
    "AutomatonTooLargeError",
    "Classification",
    "Clause",
    "ClauseError",
    "Const",
    "Decision",
    "Edge",
    "Environment",
    "Equiv",
    "EventBatch",
    "Finally",
    "Formula",
    "FormulaSyntaxError",
    "FormulaTooDeepError",
    "Globally",
    "Implies",
    "LTLShieldError",
    "Next",
    "Not",
    "Or",
    "Release",
    "SafetyClause",
    "SequentialClause",
    "Shield",
    "ShieldError",
    "Snapshot",
    "SpecCheck",
    "SpecEntry",
    "SpecError",
    "SpecTooLargeError",
    "StepResult",
    "StrongNext",
    "StrongRelease",
    "TraceError",
    "UnknownAtomWarning",
    "UnknownClauseError",
    "Until",
    "Verdict",
    "Vocabulary",
    "WeakUntil",
    "Xor",
    "__version__",
    "as_event",
    "as_formula",
    "canonical",
    "canonical_set",
    "canonical_text",
    "check_spec",
    "classify",
    "clause_from_dict",
    "clause_from_formula",
    "compile",
    "conjunction",
    "done",
    "enforced_precedence",
    "environment_line",
    "equivalent",
    "family",
    "format_spec",
    "load_spec",
    "load_spec_environment",
    "nnf",
    "parse",
    "parse_atom",
    "parse_event",
    "parse_spec",
    "parse_trace",
    "read_spec_text",
    "simplify",
    "spec_environment",
    "temporal_class",
    "to_string",
    "visit",
]

# Two functions share their name with their module: imported here, the function is bound after
# the module, as `from ltlshield import parse, classify` expects (a lazy name would lose to the
# submodule, which the import system binds on the package once anything imports it).
from ltlshield.classify import classify
from ltlshield.parse import parse

#: The module of each public name. ``import ltlshield`` loads none of them, so a command that
#: needs the parser alone does not pay for numpy or the shield.
_MODULE_OF = {
    "Automaton": "ltlshield.automaton",
    "Edge": "ltlshield.automaton",
    "Verdict": "ltlshield.automaton",
    "compile": "ltlshield.automaton",
    "Classification": "ltlshield.classify",
    "classify": "ltlshield.classify",
    "equivalent": "ltlshield.classify",
    "family": "ltlshield.classify",
    "temporal_class": "ltlshield.classify",
    "Clause": "ltlshield.clauses",
    "Environment": "ltlshield.clauses",
    "SafetyClause": "ltlshield.clauses",
    "SequentialClause": "ltlshield.clauses",
    "clause_from_dict": "ltlshield.clauses",
    "clause_from_formula": "ltlshield.clauses",
    "done": "ltlshield.clauses",
    "enforced_precedence": "ltlshield.clauses",
    "visit": "ltlshield.clauses",
    "SpecCheck": "ltlshield.consistency",
    "check_spec": "ltlshield.consistency",
    "AutomatonTooLargeError": "ltlshield.errors",
    "ClauseError": "ltlshield.errors",
    "FormulaSyntaxError": "ltlshield.errors",
    "FormulaTooDeepError": "ltlshield.errors",
    "LTLShieldError": "ltlshield.errors",
    "ShieldError": "ltlshield.errors",
    "SpecError": "ltlshield.errors",
    "SpecTooLargeError": "ltlshield.errors",
    "TraceError": "ltlshield.errors",
    "UnknownAtomWarning": "ltlshield.errors",
    "UnknownClauseError": "ltlshield.errors",
    "as_event": "ltlshield.events",
    "parse_event": "ltlshield.events",
    "parse_trace": "ltlshield.events",
    "canonical": "ltlshield.normal",
    "canonical_set": "ltlshield.normal",
    "canonical_text": "ltlshield.normal",
    "conjunction": "ltlshield.normal",
    "nnf": "ltlshield.normal",
    "simplify": "ltlshield.normal",
    "as_formula": "ltlshield.parse",
    "parse": "ltlshield.parse",
    "parse_atom": "ltlshield.parse",
    "to_string": "ltlshield.printer",
    "Decision": "ltlshield.shield",
    "EventBatch": "ltlshield.shield",
    "Shield": "ltlshield.shield",
    "Snapshot": "ltlshield.shield",
    "StepResult": "ltlshield.shield",
    "SpecEntry": "ltlshield.spec",
    "environment_line": "ltlshield.spec",
    "format_spec": "ltlshield.spec",
    "load_spec": "ltlshield.spec",
    "load_spec_environment": "ltlshield.spec",
    "parse_spec": "ltlshield.spec",
    "read_spec_text": "ltlshield.spec",
    "spec_environment": "ltlshield.spec",
    "FALSE": "ltlshield.syntax",
    "TRUE": "ltlshield.syntax",
    "And": "ltlshield.syntax",
    "Atom": "ltlshield.syntax",
    "Const": "ltlshield.syntax",
    "Equiv": "ltlshield.syntax",
    "Finally": "ltlshield.syntax",
    "Formula": "ltlshield.syntax",
    "Globally": "ltlshield.syntax",
    "Implies": "ltlshield.syntax",
    "Next": "ltlshield.syntax",
    "Not": "ltlshield.syntax",
    "Or": "ltlshield.syntax",
    "Release": "ltlshield.syntax",
    "StrongNext": "ltlshield.syntax",
    "StrongRelease": "ltlshield.syntax",
    "Until": "ltlshield.syntax",
    "WeakUntil": "ltlshield.syntax",
    "Xor": "ltlshield.syntax",
    "Vocabulary": "ltlshield.vocabulary",
}


def __getattr__(name: str) -> Any:
    module = _MODULE_OF.get(name)
    if module is None:
        raise AttributeError(f"module 'ltlshield' has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value  # the next lookup is an ordinary attribute
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
