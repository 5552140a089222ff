"""The mission-rule corpus: clause sets rendered into English by a domain grammar (no LLM).

Every row is a pure function of ``(seed, split, index)``. A row is drawn in three steps:

1. an environment in the paper's Table I ranges (3-6 depots, 15-100 tasks, 3-6 species of 3-6
   robots each);
2. rule statements ("groups"): a *safety* group (robots R, forbidden places P), a *sequential*
   group (tasks A that must be done before tasks B) or a *chain* (tasks c1, c2, ... in execution
   order), checked so that no clause repeats and the precedences have no cycle; two
   precedences may share a task (a *linked pair*: "task 9 waits for task 3, and task 10 waits
   for task 9"), and are then stated in one sentence;
3. English text from the tables of :mod:`nl2ltl.corpus._grammar`: an idiom per group (or one for a
   linked pair), a style frame per sentence, list and noun variants, and (in hard rows)
   distractors that state no constraint, as sentences of their own, inside a rule's idiom
   ("robot 11 is allowed at depot 2, but robot 12 is not") or next to a rule in its sentence.

A number has one role in one group, and the numbers of a group are contiguous among the rule
numbers of the text (role-"none" numbers may sit between them), so a tagger that opens a group
at its first number and continues it to the next group's first number can represent every row.
A task between two others ("task 40 goes after task 35 but before task 41") is therefore
written as two statements that name the middle task twice ("task 40 goes after task 35, and
task 40 goes before task 41").

Besides the paper's chat rows, each row carries the character span and *role* of every number of
its text, so that a translator can be trained to tag numbers. The answer is a function of the
tagged numbers alone (:func:`groups_from_spans` then :func:`expand`):

>>> from nl2ltl.schema import Environment
>>> env = Environment(num_agents=9, num_tasks=15, num_depots=3)
>>> # "Task 5 is off limits to robots 3 and 4":
>>> expand([[("task", 5), ("robot", 3), ("robot", 4)]], env)
[{'type': 'safety', 'agent_id': 3, 'node_id': 8}, {'type': 'safety', 'agent_id': 4, 'node_id': 8}]
>>> expand([[("chain", 8), ("chain", 9), ("chain", 10)]], env)  # "task 8, then 9, then 10"
... # doctest: +NORMALIZE_WHITESPACE
[{'type': 'sequential', 'predecessor_task_id': 8, 'successor_task_id': 9},
 {'type': 'sequential', 'predecessor_task_id': 9, 'successor_task_id': 10}]

Besides the rule idioms, rows hold the kinds of an operator's message that the translator reads
through its message reading and normalisation (:mod:`~nl2ltl.corpus.message`: number words,
times of day, exceptions, relative clauses, "only then", passives, statements that state no
rule, corrections and withdrawals); ``meta["kinds"]`` names them, ``meta["tagged"]`` gives the
rule statements the tagger reads of the row and ``meta["reversed"]`` those the message reading
turns around afterwards, and the numbers of a message kind have role "none" in the spans.

Idioms whose ``marker`` string is in :data:`HELD_OUT` never occur in train rows; about a third of
the simple and hard test rows use at least one of them (``meta["held_out"]``).

The modules: :mod:`~nl2ltl.corpus.generate` (rows, splits, files, ``python -m nl2ltl.corpus``),
:mod:`~nl2ltl.corpus.plan` (rule statements), :mod:`~nl2ltl.corpus.sentence` and
:mod:`~nl2ltl.corpus.wording` (their English), :mod:`~nl2ltl.corpus.message` (the message
kinds), :mod:`~nl2ltl.corpus._grammar` (the tables).
"""

from nl2ltl.corpus.generate import (
    HELD_OUT,
    IDIOMS,
    ROLES,
    SPLITS,
    STYLES,
    expand,
    generate_rows,
    groups_from_spans,
    main,
    test_split,
    write_corpus,
)

__all__ = [
    "HELD_OUT",
    "IDIOMS",
    "ROLES",
    "SPLITS",
    "STYLES",
    "expand",
    "generate_rows",
    "groups_from_spans",
    "main",
    "test_split",
    "write_corpus",
]
