"""The templates file of the corpus grammar: it loads, and a broken entry is named in the error."""

from __future__ import annotations

import time
from importlib import resources

import pytest

import nl2ltl.corpus._grammar as grammar
from nl2ltl.corpus._entries import ChainForm
from nl2ltl.corpus._templates import TemplateError, load_templates, parse_templates

SHIPPED = resources.files("nl2ltl").joinpath("data", "templates.toml").read_text(encoding="utf-8")


def broken(old: str, new: str) -> str:
    """The shipped file with one piece of text replaced (it must occur)."""
    assert old in SHIPPED, old
    return SHIPPED.replace(old, new, 1)


def test_the_shipped_file_is_the_grammar_the_generator_reads():
    """load_templates() gives the very groups _grammar exposes, in the file's order."""
    shipped = load_templates()
    assert shipped == grammar._SHIPPED
    assert shipped.safety[0].id == "safety.never"
    assert shipped.chain[0].full[0] == ChainForm("do ", ", then ", ", then ")
    assert shipped.reasons["safety"][0].id == "reason"  # a group's key is its phrases' default
    assert dict(shipped.number_ranges)["n"] == (100, 10000)


def test_loading_takes_milliseconds():
    """Reading and checking the file is cheap (it runs whenever the generator is imported)."""
    start = time.perf_counter()
    load_templates()
    assert time.perf_counter() - start < 0.5


def test_a_file_path_loads_and_names_itself_in_errors(tmp_path):
    """A path loads as the shipped file does; its errors name that file."""
    path = tmp_path / "mine.toml"
    path.write_text(SHIPPED, encoding="utf-8")
    assert load_templates(path) == load_templates()
    path.write_text(broken("[[safety]]\nid = ", "[[safety]]\nid = 3\n#"), encoding="utf-8")
    with pytest.raises(TemplateError, match=r"^mine\.toml: \[\[safety\]\] entry 1: id must be"):
        load_templates(path)


@pytest.mark.parametrize(
    ("old", "new", "message"),
    [
        (  # an unknown placeholder
            '"{R} must never visit {P/or}"',
            '"{R} must never visit {Q}"',
            "[[safety]] entry 1 (\"safety.never\"): '{R} must never visit {Q}' has an unknown "
            "placeholder {Q}; this group's are {R}, {P}, {xR}, {xP}, {xT}, {R/or}, {P/or}, "
            "{one|many:R}, {one|many:P}",
        ),
        (  # an id that states no constraint, in a group that has none
            '"{B1} goes after {A1}, and {A2} goes before {B2}"',
            '"{B1} goes after {A1}, and {A2} goes before {B2} but not {xT}"',
            '[[linked]] entry 1 ("prec.link.sandwich"): \'{B1} goes after {A1}, and {A2} goes '
            "before {B2} but not {xT}' has an unknown placeholder {xT}; this group's are {A1}, "
            "{B1}, {A2}, {B2}, {A1/or}, {B1/or}, {A2/or}, {B2/or}, {one|many:A1}, "
            "{one|many:B1}, {one|many:A2}, {one|many:B2}",
        ),
        (  # a choice of words by the size of a list that is not the group's
            '"{R} {is|are:R} banned from {P}"',
            '"{R} {is|are:A} banned from {P}"',
            "[[safety]] entry 5 (\"safety.banned\"): '{R} {is|are:A} banned from {P}' has an "
            "unknown placeholder {is|are:A}",
        ),
        (  # a rule template that leaves out one of its lists
            '"{R} must avoid {P}"',
            '"{R} must avoid it"',
            "[[safety]] entry 9 (\"safety.avoid\"): '{R} must avoid it' does not name {P}",
        ),
        (
            '"{R} must avoid {P}"',
            '"{R} must avoid {P"',
            "'{R} must avoid {P' has a brace that opens or closes no placeholder",
        ),
        (  # a misspelt key
            'id = "safety.must_not"\nfull',
            'id = "safety.must_not"\nful',
            "[[safety]] entry 2 (\"safety.must_not\"): unknown key 'ful' (known: id, full, brief, "
            "styles, marker, reasoned)",
        ),
        (
            'id = "safety.must_not"\nfull = [',
            'id = "safety.must_not"\nfull = []\nfoo = [',
            "unknown key 'foo'",
        ),
        (  # a held-out marker that one template lacks
            '"{R} {is|are:R} barred from {P}", ',
            '"{R} {is|are:R} kept from {P}", ',
            "[[safety]] entry 24 (\"safety.barred\"): marker 'barred from' is not in "
            "'{R} {is|are:R} kept from {P}'",
        ),
        (
            'styles = "fue"\n',
            'styles = "fub"\n',
            "styles 'fub' may hold only the letters 'fcue'",
        ),
        (  # a chain form without its middle placeholder
            '"do {first}, then {next}, then {last}"',
            '"do {first}, then {last}"',
            "[[chain]] entry 1 (\"chain.then\"): 'do {first}, then {last}' must hold {first}, "
            "{next}, {last} in order",
        ),
        (
            'items = "list"',
            'items = "some"',
            'items must be "first", "all" or "list", got \'some\'',
        ),
        (  # a phrase placeholder of another group
            '{ id = "frame.formal.note", text = "Note: {S}." }',
            '{ id = "frame.formal.note", text = "Note: {S} {d}." }',
            "[frames.formal] phrase 2 (\"frame.formal.note\"): 'Note: {S} {d}.' has an unknown "
            "placeholder {d}; this group's are {s}, {S}, {r}",
        ),
        (  # a reason that names an id (reasons hold numbers only)
            '"the floor is wet"',
            '"the floor of {p} is wet"',
            "[reasons.safety] phrase 1 (\"reason\"): 'the floor of {p} is wet' has an unknown "
            "placeholder {p}; this group's are {time}, {w}, {cnt_r}, {cnt_t}, {n}, {k}, {pct}, {c}",
        ),
        (
            '"{a}; {b}"',
            '"{b}; {a}"',
            "[joiners] phrase 2 (\"join.semicolon\"): '{b}; {a}' must start with {a}",
        ),
        ('"{s}, but {d}"', '"{s}, but {s}"', "'{s}, but {s}' must hold {s} once"),
        ('check = "idle"', 'check = "busy"', "check must be one of"),
        ('["word", "bot", 2]', '["word", "bot", 0]', "[nouns]: robot: ['word', 'bot', 0] must be"),
        ("n = [100, 10000]", "n = [100, 10]", "range n must be [low, high]"),
        (
            'id = "safety.must_not"',
            'id = "safety.never"',
            "id 'safety.never': is used by two entries; give each its own",
        ),
        ("\n[mixers]\n", "\n[mixes]\n", "[mixes]: unknown group (known: safety, precedence,"),
        ('formal = "."\n', "", "[end]: missing key 'formal'"),
        ('"delivery" = "deliveries"', '"delivery" = ["deliveries"]', "[plurals]: delivery must"),
        ("[[safety]]\nid", "[[safety]\nid", "templates.toml: not TOML: "),
    ],
)
def test_a_broken_entry_is_named_in_the_error(old, new, message):
    """Each kind of mistake raises TemplateError with the group, the entry and what is wrong."""
    with pytest.raises(TemplateError) as caught:
        parse_templates(broken(old, new))
    assert message in str(caught.value)


def test_a_missing_group_is_named():
    """A file without one of its groups says which."""
    start = SHIPPED.index("\n[mixers]\n")
    text = SHIPPED[:start] + SHIPPED[SHIPPED.index("\n[reasons.safety]") :]
    with pytest.raises(TemplateError, match=r"^templates\.toml: \[mixers\]: missing group"):
        parse_templates(text)
