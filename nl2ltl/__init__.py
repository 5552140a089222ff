"""nl2ltl: operators' rules in plain English to ltlshield clauses.

The shipped translator tags every number of a command with its role (robot, forbidden place,
predecessor, successor, chain task or none), decodes only complete rule statements and expands
them into the paper's clause objects; it runs on a CPU in a few milliseconds.

>>> from nl2ltl import translate
>>> translate("Task 4 must be finished before task 9; robot 2 may not enter depot 1.",
...           num_agents=12, num_tasks=30, num_depots=4)  # doctest: +NORMALIZE_WHITESPACE
[{'type': 'sequential', 'predecessor_task_id': 4, 'successor_task_id': 9},
 {'type': 'safety', 'agent_id': 2, 'node_id': 1}]

:func:`translate` reads a message as a whole (:func:`read_message`): statements that are not
hard rules (questions, hypotheticals, preferences, reports, time windows, remarks on manner) give
no clause, and later statements correct or withdraw earlier ones; the :class:`Reading` says
which statement gave what, and why the others gave nothing (a :class:`Reason`).

The package's top-level modules are the runtime: the clause schema (:mod:`~nl2ltl.schema`),
tokens and decoding (:mod:`~nl2ltl.tagging`), the text put into the tagger's words first
(:mod:`~nl2ltl.normalise`, with ranges of ids in :mod:`~nl2ltl.ranges`), the rule baseline
(:mod:`~nl2ltl.rules`) and its word classes (:mod:`~nl2ltl.lexicon`), the message reading
(:mod:`~nl2ltl.mentions`, :mod:`~nl2ltl.statements`, :mod:`~nl2ltl.corrections`,
:mod:`~nl2ltl.discourse`), the network (:mod:`~nl2ltl.model`) and its word vectors
(:mod:`~nl2ltl.vectors`), the optional encoder and language-model translators
(:mod:`~nl2ltl.encoder`, :mod:`~nl2ltl.hf`), the translators by name (:mod:`~nl2ltl.translate`)
and the command line (:mod:`~nl2ltl.cli`). Above it, and never read by it:
:mod:`nl2ltl.corpus` (the generated corpus), :mod:`nl2ltl.training` (the taggers' training,
the word-vector builder, the evaluation) and :mod:`nl2ltl.llm` (fine-tuning language models).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ltlshield.lazy import lazy_package

if TYPE_CHECKING:  # what `from nl2ltl import X` gives; imported on first use (below)
    from nl2ltl.discourse import Reading, read_message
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
    from nl2ltl.statements import Reason
    from nl2ltl.translate import TaggerTranslator, Translator, get_translator, translate

__all__ = [
    "SYSTEM_PROMPT",
    "AnswerError",
    "Environment",
    "NL2LTLError",
    "Reading",
    "Reason",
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
    "read_message",
    "translate",
]

#: The module of each public name. ``import nl2ltl`` loads none of them (PEP 562): the
#: translator loads numpy and its weights, which ``nl2ltl --help`` and the corpus do without.
_MODULE_OF = {
    "SYSTEM_PROMPT": "nl2ltl.schema",
    "AnswerError": "nl2ltl.schema",
    "Environment": "nl2ltl.schema",
    "NL2LTLError": "nl2ltl.schema",
    "TranslationError": "nl2ltl.schema",
    "UnknownIdError": "nl2ltl.schema",
    "canonical_json": "nl2ltl.schema",
    "chat_row": "nl2ltl.schema",
    "check_clauses": "nl2ltl.schema",
    "clause_in_words": "nl2ltl.schema",
    "clause_to_ltl": "nl2ltl.schema",
    "parse_answer": "nl2ltl.schema",
    "Reading": "nl2ltl.discourse",
    "read_message": "nl2ltl.discourse",
    "Reason": "nl2ltl.statements",
    "TaggerTranslator": "nl2ltl.translate",
    "Translator": "nl2ltl.translate",
    "get_translator": "nl2ltl.translate",
    "translate": "nl2ltl.translate",
}


# `translate` is a function named like its module: it stays the function
lazy_package(__name__, _MODULE_OF)
