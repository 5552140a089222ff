"""ltlshield: temporal-logic rules, compiled to minimal automata, enforced by a runtime shield.

>>> from ltlshield import Shield, compile
>>> compile("G !visit(r3, n12)").num_states
3
>>> Shield(["G !visit(r3, n12)"]).allows("visit(r3, n12)")
False
"""

from ltlshield.automaton import Automaton, Edge, Verdict, compile
from ltlshield.classify import Classification, classify, equivalent, family, temporal_class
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
from ltlshield.consistency import SpecCheck, check_spec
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
from ltlshield.events import as_event, parse_event, parse_trace
from ltlshield.normal import canonical, canonical_set, canonical_text, conjunction, nnf, simplify
from ltlshield.parse import as_formula, parse, parse_atom
from ltlshield.printer import to_string
from ltlshield.shield import Decision, EventBatch, Shield, Snapshot, StepResult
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
from ltlshield.vocabulary import Vocabulary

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
