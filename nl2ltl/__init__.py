"""nl2ltl: operators' rules in plain English to ltlshield clauses.

The shipped translator tags every number of a command with its role (robot, forbidden place,
predecessor, successor, chain task or none), decodes only complete rule statements and expands
them into the paper's clause objects; it runs on a CPU in a few milliseconds.

>>> from nl2ltl import translate
>>> translate("Task 4 must be finished before task 9; robot 2 may not enter depot 1.",
...           num_agents=12, num_tasks=30, num_depots=4)  # doctest: +NORMALIZE_WHITESPACE
[{'type': 'sequential', 'predecessor_task_id': 4, 'successor_task_id': 9},
 {'type': 'safety', 'agent_id': 2, 'node_id': 1}]
"""

from nl2ltl.schema import (
    SYSTEM_PROMPT,
    AnswerError,
    Environment,
    NL2LTLError,
    TranslationError,
    UnknownIdError,
    canonical_json,
    chat_row,
    check_clauses,
    clause_in_words,
    clause_to_ltl,
    parse_answer,
)
from nl2ltl.translate import TaggerTranslator, Translator, get_translator, translate

__all__ = [
    "SYSTEM_PROMPT",
    "AnswerError",
    "Environment",
    "NL2LTLError",
    "TaggerTranslator",
    "TranslationError",
    "Translator",
    "UnknownIdError",
    "canonical_json",
    "chat_row",
    "check_clauses",
    "clause_in_words",
    "clause_to_ltl",
    "get_translator",
    "parse_answer",
    "translate",
]
