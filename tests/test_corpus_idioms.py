"""The idioms of the corpus: which are held out (their markers, their share of each family and
of the test splits, never in train), which reach which split, and how linked pairs and
contrasts are placed."""

from __future__ import annotations

import itertools
from collections import Counter

import nl2ltl.corpus._grammar as grammar
from nl2ltl.corpus import (
    HELD_OUT,
    IDIOMS,
    groups_from_spans,
)
from tests.corpus_rows import all_rows, text_of

# -- held-out idioms ---------------------------------------------------------------------------


def markers_in(text):
    low = text.casefold()
    return {m for m in HELD_OUT if m in low}


def test_held_out_is_the_set_of_markers():
    """HELD_OUT holds the markers of the held-out idioms, about a fifth of each rule family."""
    assert {m for m in IDIOMS.values() if m} == HELD_OUT
    for family in ("safety.", "prec.", "chain."):
        ids = [i for i in IDIOMS if i.startswith(family)]
        share = sum(IDIOMS[i] is not None for i in ids) / len(ids)
        assert 0.15 <= share <= 0.3, family


def test_train_never_uses_held_out_idioms(corpus):
    """No held-out marker occurs in any train text (case-insensitively)."""
    for row in corpus["train"][1]:
        assert not markers_in(text_of(row)), text_of(row)
        assert row["meta"]["held_out"] is False


def test_held_out_flag_matches_the_text(corpus, tests_splits):
    """meta.held_out is true exactly when the text contains a held-out marker."""
    rows = all_rows(corpus) + tests_splits["simple"] + tests_splits["hard"]
    for row in rows:
        assert row["meta"]["held_out"] == bool(markers_in(text_of(row))), text_of(row)


def test_held_out_idioms_have_a_fair_share_of_the_test_splits(tests_splits):
    """25-45% of simple and hard rows use a held-out idiom, and every marker occurs."""
    seen: set[str] = set()
    for rows in tests_splits.values():
        share = sum(r["meta"]["held_out"] for r in rows) / len(rows)
        assert 0.25 <= share <= 0.45
        for row in rows:
            seen |= markers_in(text_of(row))
    assert seen == HELD_OUT


# -- new constructions ------------------------------------------------------------------------


NEW_RULE_IDIOMS = [
    i
    for i in IDIOMS
    if i.startswith(("safety.", "prec.", "chain.", "mix."))
    and i
    not in {
        *("safety.never", "safety.must_not", "safety.may_not", "safety.keep_away"),
        *("safety.banned", "safety.stay_out", "safety.not_allowed", "safety.forbidden"),
        *("safety.avoid", "safety.off_limits", "safety.set_foot", "safety.no_access"),
        *("safety.keep_clear", "safety.do_not_send", "safety.no_circumstances"),
        *("safety.not_permitted", "safety.closed_to", "safety.prohibited", "safety.no_entry"),
        *("safety.let_near", "safety.cant_go", "safety.keep_out", "safety.so_there"),
        *("safety.barred", "safety.steer_clear", "safety.no_go", "safety.out_of_bounds"),
        *("safety.kept_out", "prec.before", "prec.after", "prec.prior_to", "prec.only_once"),
        *("prec.not_until", "prec.first_then", "prec.depends_on", "prec.prerequisite"),
        *("prec.wait_for", "prec.cannot_start", "prec.ahead_of", "prec.precede"),
        *("prec.requires_first", "prec.blocked_until", "prec.wait_till", "prec.so_wait"),
        *("prec.earlier_than", "prec.contingent_on", "prec.hold_off", "prec.in_advance_of"),
        *("chain.then", "chain.first_finally", "chain.in_that_order", "chain.order_listed"),
        *("chain.in_sequence", "chain.followed_by", "chain.start_end", "chain.after_that"),
        *("chain.sequence_is", "chain.arrow", "chain.so_line", "chain.and_then"),
        *("chain.order_given", "chain.sequentially"),
    }
]


def test_new_constructions_have_a_fifth_held_out():
    """About a fifth of the new rule idioms (and sentence mixers) are held out."""
    assert len(NEW_RULE_IDIOMS) >= 40
    share = sum(IDIOMS[i] is not None for i in NEW_RULE_IDIOMS) / len(NEW_RULE_IDIOMS)
    assert 0.15 <= share <= 0.3


def test_markers_are_literal_in_their_entry_and_nowhere_else():
    """A held-out marker is in every template of its entry and in no other entry's."""

    def texts(e):
        if isinstance(e, grammar.Idiom):
            return [*e.full, *e.brief]
        if isinstance(e, grammar.ChainIdiom):  # its last joiner and suffix are always used
            return [f.prefix + f.last + f.suffix for f in (*e.full, *e.brief)]
        return [e.text]

    for e in grammar.entries():
        for text in texts(e):
            low = text.casefold()
            assert e.marker is None or e.marker in low, (e.id, text)
            assert not {m for m in HELD_OUT if m in low and m != e.marker}, (e.id, text)


def test_train_and_hard_use_the_new_constructions(corpus, tests_splits):
    """Every new idiom that is not held out reaches train; the hard split has every one."""
    train = {i for r in corpus["train"][1] for i in r["meta"]["idioms"]}
    hard = {i for r in tests_splits["hard"] for i in r["meta"]["idioms"]}
    assert {i for i in NEW_RULE_IDIOMS if IDIOMS[i] is None} <= train
    assert set(NEW_RULE_IDIOMS) <= hard
    share = sum(
        any(i in NEW_RULE_IDIOMS for i in r["meta"]["idioms"]) for r in corpus["train"][1]
    ) / len(corpus["train"][1])
    assert 0.35 < share < 0.75  # a mix: the older idioms keep their place


def test_contrasts_and_mixed_sentences_stay_out_of_simple_rows(tests_splits):
    """Idioms with ids of role none, and rule-plus-distractor sentences, are for hard rows."""
    hard_only = {e.id for e in grammar.entries() if getattr(e, "hard_only", False)}
    assert {"safety.but_not", "safety.fine_but", "safety.let_do", "prec.but_not"} <= hard_only
    for row in tests_splits["simple"]:
        assert not hard_only & set(row["meta"]["idioms"])
        assert not any(i.startswith("mix.") for i in row["meta"]["idioms"])
    used = Counter(i for r in tests_splits["hard"] for i in r["meta"]["idioms"])
    assert all(used[i] > 0 for i in hard_only)


def test_linked_pairs_share_a_task_and_a_sentence(tests_splits):
    """A linked pair names its middle task in both statements, in one sentence."""
    found = 0
    for row in tests_splits["hard"] + tests_splits["simple"]:
        if not any(i.startswith("prec.link.") for i in row["meta"]["idioms"]):
            continue
        groups = groups_from_spans(text_of(row), row["spans"])
        pairs = [
            (g, h)
            for g, h in itertools.pairwise(groups)
            if {r for r, _ in g} == {r for r, _ in h} == {"pred", "succ"}
            and [n for r, n in g if r == "succ"] == [n for r, n in h if r == "pred"]
        ]
        assert pairs, text_of(row)
        found += 1
    assert found > 20


def test_rule_idiom_ids_are_unique():
    """No two rule idioms share an id (``IDIOMS`` is keyed by it; distractors share theirs)."""
    rules = (grammar.Idiom, grammar.ChainIdiom)
    ids = Counter(e.id for e in grammar.entries() if isinstance(e, rules))
    assert [i for i, n in ids.items() if n > 1] == []
