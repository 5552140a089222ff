"""A message read as a whole through the shipped translator: what is set aside and why, what
later statements correct, what a refused statement leaves, and ``nl2ltl translate``'s report."""

from __future__ import annotations

import dataclasses
import io
import json

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from nl2ltl import Reason, UnknownIdError, get_translator, translate
from nl2ltl import read_message as _read_message
from nl2ltl.cli import main
from nl2ltl.discourse import Reading
from nl2ltl.rules import RuleTranslator
from nl2ltl.schema import Environment, chat_row
from nl2ltl.training.evaluate import evaluate
from tests.messages import ENV, NOT_RULES, RULES

E = Environment(**ENV)


def read_message(text: str, env: Environment, **kw) -> Reading:
    """The shipped translator's reading of a message (another ``translator=`` if given)."""
    return _read_message(text, env, translator=kw.pop("translator", get_translator("default")))


TRANSLATE = ["translate", "--agents", "12", "--tasks", "30", "--depots", "4"]


def _safety(robot: int, node: int) -> dict:
    return {"type": "safety", "agent_id": robot, "node_id": node}


def _order(a: int, b: int) -> dict:
    return {"type": "sequential", "predecessor_task_id": a, "successor_task_id": b}


def _where(reading: Reading) -> dict[int, str]:
    """Where each statement ended up: gave clauses, skipped, corrected another or refused."""
    out: dict[int, str] = {}
    for s in reading.sources:
        out[s.number] = "clauses"
    for k in reading.skipped:
        assert k.statement.number not in out, k
        out[k.statement.number] = str(k.reason)
    for c in reading.corrections:
        assert c.statement.number not in out, c
        out[c.statement.number] = c.action
    for e in reading.errors:
        assert e.statement.number not in out, e
        out[e.statement.number] = "error"
    return out


# -- statements that are not hard rules --------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "reason"), [(t, r) for r, ts in NOT_RULES.items() for t in ts], ids=str
)
def test_a_statement_that_is_not_a_hard_rule_gives_no_clause_beside_a_rule(text, reason):
    """Through the shipped translator, a question, hypothetical, preference, report, time
    window or manner remark gives no clause, alone or after a rule, and is reported with its
    reason."""
    assert translate(text, **ENV) == []
    rule = "Keep robot 2 out of depot 1."
    reading = read_message(f"{rule} {text}", E)
    assert list(reading.clauses) == RULES[rule]
    assert [(k.statement.text, k.reason) for k in reading.skipped] == [(text, reason)]


def test_permissions_lifted_bans_and_chatter_give_no_clause_and_say_why():
    """The translator's own silences are reported too: a greeting names no ids, a permission, a
    lifted ban, a count that names no rule."""
    reading = read_message(
        "Good morning! Robot 5 may visit task 9. Robot 2 is no longer banned from depot 1. "
        "Robot 3 must never enter task 5.",
        E,
    )
    assert list(reading.clauses) == [_safety(3, 9)]
    assert [(k.statement.number, k.reason) for k in reading.skipped] == [
        (1, Reason.NO_IDS),
        (2, Reason.PERMISSION),
        (3, Reason.LIFTED),
    ]
    assert [s.number for s in reading.sources] == [4]


def test_a_rule_that_follows_another_still_reads_it():
    """The rule statements are read together: a follow-up borrows from the statement before it
    and its clause is credited to the follow-up; "same for" widens the rule it follows."""
    reading = read_message(
        "Keep unit 2 away from depot 0. Is depot 3 open? Also keep it away from task 5.", E
    )
    assert list(reading.clauses) == [_safety(2, 0), _safety(2, 9)]
    assert [s.number for s in reading.sources] == [1, 3]
    reading = read_message("Keep unit 2 away from depot 0. Is depot 3 open? Same for unit 7.", E)
    assert list(reading.clauses) == [_safety(2, 0), _safety(7, 0)]
    assert [(c.statement.number, c.action) for c in reading.corrections] == [(3, "widen")]
    reading = read_message("Robot 2 must avoid depot 1. Also keep it away from task 5.", E)
    assert list(reading.clauses) == [_safety(2, 1), _safety(2, 9)]


# -- corrections ------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "clauses", "actions"),
    [
        ("Robot 6 must stay out of depot 2 - no, depot 3.", [_safety(6, 3)], ["replace"]),
        ("Robot 10 must avoid depot 2. Make that robot 11.", [_safety(11, 2)], ["replace"]),
        ("Robot 10 must avoid depot 2, no, make that robot 11.", [_safety(11, 2)], ["replace"]),
        ("Robot 3 must avoid depot 1. Sorry, I meant depot 2, not depot 1.", [_safety(3, 2)],
         ["replace"]),
        ("Task 5 must wait for task 2. No, task 3.", [_order(3, 5)], ["replace"]),
        ("Robots 1, 2 and 3 must avoid depot 1. Actually only robots 1 and 2.",
         [_safety(1, 1), _safety(2, 1)], ["replace"]),
        ("Robots 3 and 4 must avoid depot 1 - not robot 4.", [_safety(3, 1)], ["narrow"]),
        ("Robot 3 must avoid depot 1. Robot 5 too.", [_safety(3, 1), _safety(5, 1)], ["widen"]),
        ("Robot 3 must avoid depot 1. Add depot 2 to that.", [_safety(3, 1), _safety(3, 2)],
         ["widen"]),
        ("Robot 3 must avoid depot 1. Correction: robot 4 must avoid depot 3.", [_safety(4, 3)],
         ["restate"]),
        ("Task 4 before task 9. I had them backwards.", [_order(9, 4)], ["reverse"]),
        ("Task 3 first, then task 8, then task 12. Actually the other way round.",
         [_order(8, 3), _order(12, 8)], ["reverse"]),
        ("Robot 3 must avoid depot 1. I had them backwards.", [], ["reverse"]),
        ("Robot 3 must avoid depot 1. Task 4 before task 5. Delete the last rule.",
         [_safety(3, 1)], ["cancel"]),
        ("Robot 4 must avoid depot 1. Robot 5 must avoid task 3. Disregard my note on robot 4.",
         [_safety(5, 7)], ["cancel"]),
        ("Robot 4 must avoid depot 1. Task 2 before task 3. Never mind the depot ban.",
         [_order(2, 3)], ["cancel"]),
        ("Task 2 before task 3. Robot 4 must avoid depot 2. Never mind the ordering.",
         [_safety(4, 2)], ["cancel"]),
        ("Robot 3 must avoid depot 1. Robot 4 must avoid depot 2. Scratch that.",
         [_safety(3, 1)], ["cancel"]),
        ("Robot 3 must avoid depot 1. Robot 4 must avoid depot 2. Forget everything about depots.",
         [], ["cancel"]),
        ("Robots 3 and 4 must avoid depot 1. Robot 3 may enter depot 1 again.", [_safety(4, 1)],
         ["lift"]),
        ("Keep robot 1 out of depot 3. The depot 3 ban no longer applies.", [], ["cancel"]),
    ],
)  # fmt: skip
def test_a_later_statement_corrects_or_withdraws_an_earlier_one(text, clauses, actions):
    """Replacements, narrowings, widenings, restatements, reversals, withdrawals and lifted
    bans give the final intent, the corrected rule in its first place."""
    reading = read_message(text, E)
    assert list(reading.clauses) == clauses
    assert [c.action for c in reading.corrections] == actions
    assert all(t.number < c.statement.number for c in reading.corrections for t in c.targets)


def test_corrections_read_ids_written_as_number_words():
    """A correction or a cancel that names its ids in words finds them, in words or digits."""
    text = "Robot six must stay out of depot two - no, depot three."
    assert translate(text, **ENV) == [_safety(6, 3)]
    assert translate("Robot ten must avoid depot 2. Make that robot eleven.", **ENV) == [
        _safety(11, 2)
    ]
    text = "Robot four must avoid depot one. Robot 5 must avoid task 3. Disregard robot four."
    assert translate(text, **ENV) == [_safety(5, 7)]
    reading = read_message("Robot four prefers depot two, but robot three must avoid depot 2.", E)
    assert list(reading.clauses) == [_safety(3, 2)]
    assert [k.reason for k in reading.skipped] == [Reason.PREFERENCE]


def test_a_reversed_safety_rule_is_withdrawn_and_reported_so():
    """A ban has no other way round: "I had them backwards" withdraws it, and says so."""
    reading = read_message(
        "Task 2 before task 3. Robot 3 must avoid depot 1. I had them backwards.", E
    )
    assert list(reading.clauses) == [_order(2, 3)]
    assert [(k.statement.number, k.reason) for k in reading.skipped] == [(2, Reason.CANCELLED)]
    assert [(c.action, [t.number for t in c.targets]) for c in reading.corrections] == [
        ("reverse", [2])
    ]


def test_a_correction_with_nothing_to_correct_changes_nothing_and_says_so():
    """A correction first in a message, or one that names no earlier rule, is reported as
    unresolved; a restated rule with nothing before it is a rule."""
    reading = read_message("Scratch that. Robot 3 must never enter task 5.", E)
    assert list(reading.clauses) == [_safety(3, 9)]
    assert [(k.statement.number, k.reason) for k in reading.skipped] == [(1, Reason.UNRESOLVED)]
    reading = read_message("Robot 3 must never enter task 5. Disregard my note on robot 9.", E)
    assert list(reading.clauses) == [_safety(3, 9)]
    assert reading.skipped[0].reason is Reason.UNRESOLVED
    text = "Correction to my last message: unit 4 must avoid depot 2 and depot 3."
    assert translate(text, **ENV) == [_safety(4, 2), _safety(4, 3)]


# -- one misread does not sink the message ------------------------------------------------


def test_a_refused_statement_is_named_and_the_others_are_read():
    """An unknown id is an error that names its statement; the reading keeps the other
    statements' clauses, and translate() raises the error with the statement in it."""
    text = "Robot 3 must avoid depot 1. Robot 40 must avoid depot 2. Task 1 before task 2."
    reading = read_message(text, E)
    assert list(reading.clauses) == [_safety(3, 1), _order(1, 2)]
    assert [e.statement.number for e in reading.errors] == [2]
    err = reading.errors[0].error
    assert isinstance(err, UnknownIdError) and (err.kind, err.id, err.limit) == ("robot", 40, 12)
    assert str(err) == (
        'statement 2 ("Robot 40 must avoid depot 2."): robot 40 does not exist '
        "(the environment has robots 0..11)"
    )
    with pytest.raises(UnknownIdError, match=r'statement 2 \("Robot 40 must avoid depot 2\."\)'):
        translate(text, **ENV)
    assert _where(reading) == {1: "clauses", 2: "error", 3: "clauses"}


def test_the_evaluation_scores_the_clauses_of_the_statements_it_could_read():
    """A command with a refused statement is not parse_ok, but its other clauses still count."""
    text = "Robot 3 must avoid depot 1. Robot 40 must avoid depot 2."
    summary, errors = evaluate(RuleTranslator(), [chat_row(text, E, [_safety(3, 1)])])
    assert (summary["parse_ok"], summary["exact"]) == (0.0, 1.0)
    assert not errors


# -- properties ---------------------------------------------------------------------------

_RULE_TEXTS = st.lists(st.sampled_from(sorted(RULES)), min_size=1, max_size=4, unique=True)
_NOT_RULE_TEXTS = st.sampled_from(sorted(t for ts in NOT_RULES.values() for t in ts))


@settings(max_examples=60, deadline=None)
@given(_RULE_TEXTS, _NOT_RULE_TEXTS, st.integers(min_value=0, max_value=4))
def test_adding_a_statement_that_is_not_a_rule_never_changes_the_clauses(rules, extra, at):
    """Wherever a question, hypothetical, preference, report, time window or manner remark is
    put into a message of rules, the clauses stay those of the rules."""
    base = read_message(" ".join(rules), E)
    parts = list(rules)
    parts.insert(min(at, len(parts)), extra)
    assert read_message(" ".join(parts), E).clauses == base.clauses
    assert list(base.clauses) == [c for r in rules for c in RULES[r]]


@settings(max_examples=40, deadline=None)
@given(_RULE_TEXTS, st.sampled_from(sorted(RULES)))
def test_a_rule_scratched_at_once_leaves_nothing(rules, last):
    """A rule followed by "Scratch that." after any rules leaves the clauses of the others."""
    rules = [r for r in rules if r != last]
    before = [c for r in rules for c in RULES[r]]
    assert list(read_message(" ".join([*rules, last, "Scratch that."]), E).clauses) == before


@settings(max_examples=40, deadline=None)
@given(
    st.integers(min_value=0, max_value=11),
    st.integers(min_value=0, max_value=3),
    st.integers(min_value=0, max_value=3),
)
def test_a_replaced_depot_reads_as_if_written_so(robot, old, new):
    """A depot replaced by "- no, depot b" reads as if depot b had been written."""
    text = f"Robot {robot} must stay out of depot {old} - no, depot {new}."
    assert translate(text, **ENV) == [_safety(robot, new)]


@settings(max_examples=40, deadline=None)
@given(st.integers(min_value=0, max_value=29), st.integers(min_value=0, max_value=29))
def test_a_reversed_precedence_is_the_other_way_round(a, b):
    """A precedence followed by "I had them backwards" is b before a; reversed twice, a before
    b."""
    first = f"Task {a} must be completed before task {b}."
    expected = [_order(b, a)] if a != b else []
    assert translate(f"{first} I had them backwards.", **ENV) == expected
    twice = translate(f"{first} I had them backwards. No, the other way round.", **ENV)
    assert twice == ([_order(a, b)] if a != b else [])


@settings(max_examples=40, deadline=None)
@given(
    st.lists(
        st.sampled_from(
            [*sorted(RULES), "Scratch that.", "Make that robot 5.", "Is depot 2 open?",
             "Ideally robot 4 avoids task 3.", "Robot 40 must avoid depot 1.", "Thanks!",
             "Robot 6 may visit task 7.", "I had them backwards.", "Not robot 7."]
        ),
        max_size=6,
    )
)  # fmt: skip
def test_every_statement_ends_up_in_exactly_one_place(parts):
    """Each statement gave clauses, was skipped with a reason, corrected another or was
    refused, and only one of these; every clause comes from a statement that went to the
    translator."""
    reading = read_message(" ".join(parts), E)
    assert sorted(_where(reading)) == [s.number for s in reading.statements]
    assert len(reading.sources) == len(reading.clauses)
    assert all(s.reason is None for s in reading.sources)


def test_a_reading_is_an_immutable_value():
    """The reading and its entries are frozen; to_dict gives plain JSON data."""
    reading = read_message("Robot 3 must never enter task 5. Is depot 2 open?", E)
    with pytest.raises(dataclasses.FrozenInstanceError):
        reading.clauses = ()  # type: ignore[misc]
    assert json.loads(json.dumps(reading.to_dict())) == {
        "clauses": [_safety(3, 9)],
        "sources": [1],
        "skipped": [{"statement": 2, "text": "Is depot 2 open?", "reason": "question"}],
        "corrections": [],
        "errors": [],
    }
    with pytest.raises(TypeError, match="env must be an Environment"):
        read_message("Robot 3 must avoid depot 1.", ENV)  # type: ignore[arg-type]
    with pytest.raises(TypeError, match="not a translator"):
        read_message("Robot 3 must avoid depot 1.", E, translator=object())


# -- the command line ------------------------------------------------------------------------

MESSAGE = (
    "Robot 3 must never enter task 5 - no, task 6. Is depot 2 open? "
    "Ideally robot 4 avoids depot 3. Task 4 before task 9."
)


def test_cli_lists_what_it_did_not_translate_and_the_corrections(capsys):
    """After the clauses, "not translated:" names each skipped statement with its reason and
    "corrections:" each correction; the exit status is 0."""
    assert main([*TRANSLATE, MESSAGE]) == 0
    out = capsys.readouterr().out
    assert out.splitlines() == [
        "1. robot 3 must never visit task 6 (node 10)",
        "   G !visit(r3,n10)",
        "2. task 4 must be completed before task 9",
        "   !done(t9) U done(t4)",
        "not translated:",
        '  statement 3 ("Is depot 2 open?"): a question',
        '  statement 4 ("Ideally robot 4 avoids depot 3."): a preference, not a hard rule',
        "corrections:",
        '  statement 2 ("no, task 6."): replace statement 1: now reads: '
        "Robot 3 must never enter task 6",
    ]


def test_cli_json_stays_the_clause_list_and_reading_gives_everything(capsys):
    """--json prints the plain clause list (the notes go to standard error); --reading prints
    the whole reading as one JSON object."""
    assert main([*TRANSLATE, "--json", MESSAGE]) == 0
    got = capsys.readouterr()
    assert json.loads(got.out) == [_safety(3, 10), _order(4, 9)]
    assert "not translated:" in got.err and "a question" in got.err
    assert main([*TRANSLATE, "--reading", MESSAGE]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["clauses"] == [_safety(3, 10), _order(4, 9)]
    assert data["sources"] == [1, 5]
    assert [(k["statement"], k["reason"]) for k in data["skipped"]] == [
        (3, "question"),
        (4, "preference"),
    ]
    assert data["corrections"][0]["targets"] == [1] and data["errors"] == []
    assert main([*TRANSLATE, "--reading", "--confirm", MESSAGE]) == 2
    assert "--reading prints the reading" in capsys.readouterr().err


def test_cli_confirm_shows_the_skipped_statements_before_it_asks(monkeypatch, tmp_path):
    """With --confirm the skipped statements are on screen before the first question."""
    out = io.StringIO()
    seen = []

    class Answers(io.StringIO):
        def readline(self, *args):
            seen.append(out.getvalue())
            return super().readline(*args)

    monkeypatch.setattr("sys.stdout", out)
    monkeypatch.setattr("sys.stdin", Answers("y\nn\n"))
    spec = tmp_path / "rules.ltl"
    assert main([*TRANSLATE, "--confirm", "-o", str(spec), MESSAGE]) == 0
    assert len(seen) == 2
    assert '"Is depot 2 open?"): a question' in seen[0] and "corrections:" in seen[0]
    assert "G !visit(r3,n10)" in spec.read_text()


def test_cli_names_a_refused_statement_and_still_shows_the_others(capsys):
    """A refused statement is named on standard error with exit status 2; the other
    statements' clauses are still printed."""
    assert main([*TRANSLATE, "Robot 99 must avoid task 5. Task 4 before task 9."]) == 2
    got = capsys.readouterr()
    assert "task 4 must be completed before task 9" in got.out
    assert 'statement 1 ("Robot 99 must avoid task 5."): robot 99 does not exist' in got.err
    assert main([*TRANSLATE, "--json", "Robot 99 must avoid task 5. Task 4 before task 9."]) == 2
    assert json.loads(capsys.readouterr().out) == [_order(4, 9)]
