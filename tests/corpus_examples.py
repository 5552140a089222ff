"""Examples of operator English for the construction tests: (text, pieces, nouns, clauses),
where pieces are the rule, chain and distractor templates with their slots and literal
joiners, nouns the lexicon words used, and clauses the answer in the environment ``BIG``."""

from __future__ import annotations

import nl2ltl.corpus._grammar as grammar
from nl2ltl.schema import (
    Environment,
)

BIG = Environment(num_agents=20, num_tasks=50, num_depots=4)  # task t is node 4 + t


def seq(a, b):
    return {"type": "sequential", "predecessor_task_id": a, "successor_task_id": b}


def safe(robot, node):
    return {"type": "safety", "agent_id": robot, "node_id": node}


T, D = 4, 0  # node offsets of tasks and depots in BIG
JOB, ORDER, DELIVERY = ("task", ("word", "job")), ("task", ("word", "order")), None
TEE = ("task", ("prefix", "T"))
DELIVERIES = ("task", ("word", "delivery"))
BOT, UNIT = ("robot", ("word", "bot")), ("robot", ("word", "unit"))

EXAMPLES = [
    # 1. sentence-initial subordinate clauses
    (
        "Once task 8 is done, task 15 can begin.",
        [
            (
                "rule",
                "prec.once_first",
                "once {A} {is|are:A} done, {B} can begin",
                {"A": [8], "B": [15]},
            )
        ],
        (),
        [seq(8, 15)],
    ),
    (
        "After T3 is finished, start T9.",
        [
            (
                "rule",
                "prec.after_first",
                "after {A} {is|are:A} finished, start {B}",
                {"A": [3], "B": [9]},
            )
        ],
        [TEE],
        [seq(3, 9)],
    ),
    (
        "Before job 30 starts, job 29 has to be wrapped up.",
        [
            (
                "rule",
                "prec.before_first",
                "before {B} {starts|start:B}, {A} {has|have:A} to be wrapped up",
                {"A": [29], "B": [30]},
            )
        ],
        [JOB],
        [seq(29, 30)],
    ),
    (
        "Only when job 13 is complete may job 2 begin.",
        [
            (
                "rule",
                "prec.only_when",
                "only when {A} {is|are:A} complete may {B} begin",
                {"A": [13], "B": [2]},
            )
        ],
        [JOB],
        [seq(13, 2)],
    ),
    (
        "Until task 4 is done, nobody touches task 6.",
        [
            (
                "rule",
                "prec.until_first",
                "until {A} {is|are:A} done, nobody touches {B}",
                {"A": [4], "B": [6]},
            )
        ],
        (),
        [seq(4, 6)],
    ),
    (
        "Once task 14 is done, tasks 15 and 16 can start.",
        [
            (
                "rule",
                "prec.once_first",
                "once {A} {is|are:A} done, {B} can start",
                {"A": [14], "B": [15, 16]},
            )
        ],
        (),
        [seq(14, 15), seq(14, 16)],
    ),
    # 2. negations that flip the order of mention
    (
        "Task 6 must not be started ahead of task 15.",
        [("rule", "prec.not_ahead", "{B} must not be started ahead of {A}", {"A": [15], "B": [6]})],
        (),
        [seq(15, 6)],
    ),
    (
        "Don't start order 31 until order 17 has shipped.",
        [
            (
                "rule",
                "prec.dont_before",
                "don't start {B} until {A} {has|have:A} shipped",
                {"A": [17], "B": [31]},
            )
        ],
        [ORDER],
        [seq(17, 31)],
    ),
    (
        "Task 2 cannot begin before task 10 is finished.",
        [
            (
                "rule",
                "prec.dont_before",
                "{B} cannot begin before {A} {is|are:A} finished",
                {"A": [10], "B": [2]},
            )
        ],
        (),
        [seq(10, 2)],
    ),
    (
        "Nobody starts 12 before 11 is done.",
        [
            (
                "rule",
                "prec.nobody",
                "nobody starts {B} before {A} {is|are:A} done",
                {"A": [11], "B": [12]},
                {"A", "B"},
            )
        ],
        (),
        [seq(11, 12)],
    ),
    # 3. comparatives and verbs
    (
        "Delivery 12 comes later than delivery 3.",
        [("rule", "prec.later_than", "{B} {comes|come:B} later than {A}", {"A": [3], "B": [12]})],
        [DELIVERIES],
        [seq(3, 12)],
    ),
    (
        "Task 5 comes first, task 9 second.",
        [
            (
                "rule",
                "prec.first_second",
                "{A} {comes|come:A} first, {B} second",
                {"A": [5], "B": [9]},
            )
        ],
        (),
        [seq(5, 9)],
    ),
    (
        "Task 3 has to be out of the way before task 4.",
        [
            (
                "rule",
                "prec.out_of_way",
                "{A} {has|have:A} to be out of the way before {B}",
                {"A": [3], "B": [4]},
            )
        ],
        (),
        [seq(3, 4)],
    ),
    (
        "I need task 16 done before anyone starts on task 40.",
        [
            (
                "rule",
                "prec.need_done",
                "I need {A} done before anyone starts on {B}",
                {"A": [16], "B": [40]},
            )
        ],
        (),
        [seq(16, 40)],
    ),
    (
        "Make sure delivery 26 waits for delivery 25.",
        [
            (
                "rule",
                "prec.make_sure",
                "make sure {B} {waits|wait:B} for {A}",
                {"A": [25], "B": [26]},
            )
        ],
        [DELIVERIES],
        [seq(25, 26)],
    ),
    (
        "Task 9 requires task 3.",
        [("rule", "prec.requires", "{B} {requires|require:B} {A}", {"A": [3], "B": [9]})],
        (),
        [seq(3, 9)],
    ),
    # 4. plural lists on both sides
    (
        "Tasks 6 and 7 before tasks 10 and 11.",
        [("rule", "prec.before", "{A} before {B}", {"A": [6, 7], "B": [10, 11]})],
        (),
        [seq(6, 10), seq(6, 11), seq(7, 10), seq(7, 11)],
    ),
    (
        "Tasks 1 and 2 before task 5.",
        [("rule", "prec.before", "{A} before {B}", {"A": [1, 2], "B": [5]})],
        (),
        [seq(1, 5), seq(2, 5)],
    ),
    (
        "Delivery 1 is a prerequisite for deliveries 2 and 3.",
        [
            (
                "rule",
                "prec.prerequisite",
                "{A} {is a prerequisite|are prerequisites:A} for {B}",
                {"A": [1], "B": [2, 3]},
            )
        ],
        [DELIVERIES],
        [seq(1, 2), seq(1, 3)],
    ),
    (
        "Robots 3 and 4 must stay away from depots 1 and 2.",
        [
            (
                "rule",
                "safety.stay_away",
                "{R} must stay away from {P}",
                {"R": [3, 4], "P": [("depot", 1), ("depot", 2)]},
            )
        ],
        (),
        [safe(3, 1), safe(3, 2), safe(4, 1), safe(4, 2)],
    ),
    # 5. a task between two others: two statements that name it twice
    (
        "Task 40 goes after task 35, and task 40 goes before task 41.",
        [
            (
                "rule",
                "prec.link.sandwich",
                "{B1} goes after {A1}, and {A2} goes before {B2}",
                {"A1": [35], "B1": [40], "A2": [40], "B2": [41]},
            )
        ],
        (),
        [seq(35, 40), seq(40, 41)],
    ),
    # 6. contrast and ellipsis with ids of role none
    (
        "Robot 11 is allowed at depot 2, but robot 12 is not.",
        [
            (
                "rule",
                "safety.but_not",
                "{xR} is allowed at {P}, but {R} {is|are:R} not",
                {"xR": [11], "P": [("depot", 2)], "R": [12]},
            )
        ],
        (),
        [safe(12, D + 2)],
    ),
    (
        "Robot 5 may visit task 9, but robot 6 must not.",
        [
            (
                "rule",
                "safety.but_not",
                "{xR} may visit {P}, but {R} must not",
                {"xR": [5], "P": [("task", 9)], "R": [6]},
            )
        ],
        (),
        [safe(6, T + 9)],
    ),
    (
        "Robot 9 is fine at depot 2 but must stay out of depot 3.",
        [
            (
                "rule",
                "safety.fine_but",
                "{R} {is|are:R} fine at {xP} but must stay out of {P}",
                {"R": [9], "xP": [("depot", 2)], "P": [("depot", 3)]},
            )
        ],
        (),
        [safe(9, D + 3)],
    ),
    (
        "Let bot 8 do task 4, but keep it away from task 5.",
        [
            (
                "rule",
                "safety.let_do",
                "let {R} do {xT}, but keep {it|them:R} away from {P}",
                {"R": [8], "xT": [4], "P": [("task", 5)]},
            )
        ],
        [BOT],
        [safe(8, T + 5)],
    ),
    (
        "Unit 1 can visit anything except tasks 4 and 9.",
        [
            (
                "rule",
                "safety.except",
                "{R} can visit anything except {P}",
                {"R": [1], "P": [("task", 4), ("task", 9)]},
            )
        ],
        [UNIT],
        [safe(1, T + 4), safe(1, T + 9)],
    ),
    (
        "Task 7 has to wait for task 3, but task 6 doesn't.",
        [
            (
                "rule",
                "prec.but_not",
                "{B} {has|have:B} to wait for {A}, but {xT} doesn't",
                {"B": [7], "A": [3], "xT": [6]},
            )
        ],
        (),
        [seq(3, 7)],
    ),
    (
        "Robot 2 is no longer banned from depot 1.",
        [("none", "{r} is no longer banned from {p}.", {"r": ("robot", 2), "p": ("depot", 1)})],
        (),
        [],
    ),
    (  # a distractor and a rule in one sentence
        "Robot 4 may visit depot 1, but robot 7 must avoid task 3.",
        [
            ("none", "{r} may visit {p}.", {"r": ("robot", 4), "p": ("depot", 1)}),
            ", but ",  # mix.but_before: "{d}, but {s}"
            ("rule", "safety.avoid", "{R} must avoid {P}", {"R": [7], "P": [("task", 3)]}),
        ],
        (),
        [safe(7, T + 3)],
    ),
    # 7. two statements in one sentence
    (
        "T15 then T16, and T20 then T21.",
        [
            ("chain", "chain.then", grammar.ChainForm("", " then ", " then "), [15, 16], 0),
            ", and ",
            ("chain", "chain.then", grammar.ChainForm("", " then ", " then "), [20, 21], 1),
        ],
        [TEE],
        [seq(15, 16), seq(20, 21)],
    ),
    (
        "Task 9 waits for task 3, and task 10 waits for task 9.",
        [
            (
                "rule",
                "prec.link.waits",
                "{B1} waits for {A1}, and {B2} waits for {A2}",
                {"A1": [3], "B1": [9], "A2": [9], "B2": [10]},
            )
        ],
        (),
        [seq(3, 9), seq(9, 10)],
    ),
    # 8. everyday verbs for safety
    (
        "Robot 3 can't go near depot 2.",
        [("rule", "safety.go_near", "{R} can't go near {P}", {"R": [3], "P": [("depot", 2)]})],
        (),
        [safe(3, 2)],
    ),
    (
        "Robot 3 has no business at task 7.",
        [
            (
                "rule",
                "safety.no_business",
                "{R} {has|have:R} no business at {P}",
                {"R": [3], "P": [("task", 7)]},
            )
        ],
        (),
        [safe(3, T + 7)],
    ),
    (
        "Robot 3 must never be sent to depot 1.",
        [
            (
                "rule",
                "safety.never_sent",
                "{R} must never be sent to {P/or}",
                {"R": [3], "P": [("depot", 1)]},
            )
        ],
        (),
        [safe(3, 1)],
    ),
    (
        "Keep robots 1 and 2 off task 6.",
        [("rule", "safety.keep_off", "keep {R} off {P}", {"R": [1, 2], "P": [("task", 6)]})],
        (),
        [safe(1, T + 6), safe(2, T + 6)],
    ),
    (
        "Route robot 5 around depot 3.",
        [("rule", "safety.route_around", "route {R} around {P}", {"R": [5], "P": [("depot", 3)]})],
        (),
        [safe(5, 3)],
    ),
    (
        "Robot 6 is not to enter task 2.",
        [
            (
                "rule",
                "safety.not_to",
                "{R} {is|are:R} not to enter {P/or}",
                {"R": [6], "P": [("task", 2)]},
            )
        ],
        (),
        [safe(6, T + 2)],
    ),
    (
        "Robot 6 shouldn't go to depot 0.",
        [
            (
                "rule",
                "safety.contracted",
                "{R} shouldn't go to {P/or}",
                {"R": [6], "P": [("depot", 0)]},
            )
        ],
        (),
        [safe(6, 0)],
    ),
    (
        "Robot 6 mustn't visit task 12.",
        [
            (
                "rule",
                "safety.contracted",
                "{R} mustn't visit {P/or}",
                {"R": [6], "P": [("task", 12)]},
            )
        ],
        (),
        [safe(6, T + 12)],
    ),
    (
        "Robot 7 is restricted from depot 2.",
        [
            (
                "rule",
                "safety.restricted",
                "{R} {is|are:R} restricted from {P}",
                {"R": [7], "P": [("depot", 2)]},
            )
        ],
        (),
        [safe(7, 2)],
    ),
    (
        "Robot 8 is not cleared for task 1.",
        [
            (
                "rule",
                "safety.not_cleared",
                "{R} {is|are:R} not cleared for {P/or}",
                {"R": [8], "P": [("task", 1)]},
            )
        ],
        (),
        [safe(8, T + 1)],
    ),
    # 9. pronouns inside one sentence
    (
        "Robot 3: keep it out of depot 2.",
        [
            (
                "rule",
                "safety.pronoun",
                "{R}: keep {it|them:R} out of {P}",
                {"R": [3], "P": [("depot", 2)]},
            )
        ],
        (),
        [safe(3, 2)],
    ),
    (
        "As for robots 3 and 4, they must never enter task 9.",
        [
            (
                "rule",
                "safety.pronoun",
                "as for {R}, {it|they:R} must never enter {P/or}",
                {"R": [3, 4], "P": [("task", 9)]},
            )
        ],
        (),
        [safe(3, T + 9), safe(4, T + 9)],
    ),
]
