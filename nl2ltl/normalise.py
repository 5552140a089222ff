"""An operator's text put into the words the tagger knows, before it is tagged.

The tagger (:mod:`nl2ltl.translate`) reads the roles of the numbers in a text, and it learned
them from generated English. Operators write some things the generator never does; each is
rewritten into an equivalent the tagger reads right. Every rewrite is a pattern over words and
numbers, each keeps the meaning, and none adds an id the text does not name (other than the
environment's ids of a set such as "every robot except 2") or a rule the text does not state.
In order:

1. times, dates and durations lose their numbers (:mod:`nl2ltl.times`): "from 15:00 to 17:00"
   becomes "for a while"; so do places that are not ids (:mod:`nl2ltl.other_numbers`): "berth
   2" becomes "berth"; a dispatch joined to a rule about its robot becomes the rule
   (:mod:`nl2ltl.dispatches`): "send robot 3 to depot 1 and keep it out of depot 2";
2. misspelt id nouns and ordering words are spelt right (:mod:`nl2ltl.spelling`): "taks 3
   befor tsk 5" becomes "task 3 before task 5", and a permission taken away is the ban it
   states (:mod:`nl2ltl.negations`): "can no longer use" becomes "must not use";
3. number words that name ids become digits (:mod:`nl2ltl.number_words`): "robot twelve"
   becomes "robot 12";
4. ranges of ids become lists (:mod:`nl2ltl.ranges`): "robots 0 through 4";
5. orders written as steps ("do task 1, then tasks 3 and 4, and only after both, task 7",
   "task 4 before task 5 is a must", "task 3 needs to finish before task 4") become plain
   orders (:mod:`nl2ltl.order_steps`); words of an order the tagger does not know ("feeds
   into", "is unlocked by", "is a blocker for", "between task 5 and task 7", "...
   respectively", a bare id after "before") become the ones it knows
   (:mod:`nl2ltl.order_words`); relative clauses of an order, "only then", one task ordered
   against two, "before task 9 comes task 8", places in a sequence ("task 20
   first, task 21 second") and arrows ("→") become plain orders (:mod:`nl2ltl.orders`): "task 8
   precedes task 9, which precedes task 10";
6. sets named by what they leave out become the lists of what they keep, with the
   environment's sizes (:mod:`nl2ltl.sets`): "every robot except 2 and 6", "robots 0 to 5
   except 2", "no robot other than 3 may" (last, as the orders may split a sentence in two).

Passives ("depot 2 is not to be entered by robot 9", "task 4 must be preceded by task 3") and
"once task 3 is done, task 4 may start" are read right by the tagger as they are, so they are not
rewritten.

>>> normalise("Robot twelve must stay out of deopt 3 from 15:00 to 17:00.")
'Robot 12 must stay out of depot 3 for a while.'
>>> normalise("Task 8 precedes task 9, which in turn precedes task 10.")
'Task 8 precedes task 9; task 9 precedes task 10.'
"""

from __future__ import annotations

import re

from nl2ltl.dispatches import drop_dispatches
from nl2ltl.negations import read_lost_permissions, read_spared_robots
from nl2ltl.number_words import digits_for_number_words
from nl2ltl.order_steps import read_order_steps
from nl2ltl.order_words import read_order_words
from nl2ltl.orders import (
    read_inverted_orders,
    read_only_then,
    split_relative_orders,
    split_two_orders,
)
from nl2ltl.other_numbers import drop_other_numbers
from nl2ltl.parity_sets import write_out_parity
from nl2ltl.ranges import write_out_ranges
from nl2ltl.schema import Environment
from nl2ltl.sets import write_out_sets
from nl2ltl.shared_orders import read_shared_orders
from nl2ltl.spelling import fix_spelling
from nl2ltl.times import neutralise_times

__all__ = ["normalise"]


def normalise(text: str, env: Environment | None = None) -> str:
    """``text`` with each rewrite of the module applied in turn (see the module).

    Args:
        text: one statement, or a message of several.
        env: the environment's sizes, for "every robot except ..."; without them a set over a
            whole kind loses its exception (:mod:`nl2ltl.sets`).
    """
    if not isinstance(text, str):
        raise TypeError(f"text must be a str, got {type(text).__name__}")
    if env is not None and not isinstance(env, Environment):
        raise TypeError(f"env must be an Environment or None, got {type(env).__name__}")
    text = drop_dispatches(drop_other_numbers(text))  # once: no later rewrite makes more
    for _ in range(_ROUNDS):  # one rewrite can make work for an earlier one: "befor." and
        out = _round(text, env)  # "only then" make "befor before", whose "befor" is respelt
        if out == text:
            break
        text = out
    return text


def _round(text: str, env: Environment | None) -> str:
    """Each rewrite once, in order."""
    text = neutralise_times(_AMPERSAND.sub(" and ", text))
    text = read_spared_robots(read_lost_permissions(fix_spelling(text)))
    text = digits_for_number_words(text)
    text = write_out_ranges(text)
    text = read_order_words(read_order_steps(text))
    text = read_inverted_orders(read_shared_orders(text))
    text = split_two_orders(read_only_then(split_relative_orders(text)))
    return write_out_sets(write_out_parity(text, env), env)


#: "&" between ids ("r0 & r1"): "and".
_AMPERSAND = re.compile(r"(?<=\d)\s*&\s*(?=(?:robots?|r|tasks?|t|depots?|d|dep)?\s*#?\d)", re.I)

#: How many rounds of the rewrites at most, each on the text of the last (most texts take one,
#: and a second that finds nothing to rewrite; a clause repeated many times can take one round
#: each, so the cap is well above that).
_ROUNDS = 16
