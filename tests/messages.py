"""Operator messages written for the message-reading tests: statements of each kind that is not a
hard rule, and plain rules with their clauses (in an environment of 12 robots, 30 tasks and 4
depots)."""

from __future__ import annotations

from nl2ltl.statements import Reason

#: The environment the clauses below are written for.
ENV = {"num_agents": 12, "num_tasks": 30, "num_depots": 4}

#: Statements that state no hard rule, by kind; each names ids, and the raw tagger reads a rule
#: into most of them.
NOT_RULES = {
    Reason.QUESTION: [
        "Can robot 3 use depot 2 today?",
        "Is robot 5 still banned from task 7?",
        "Should robot 8 avoid depot 1?",
        "Why is task 4 waiting for task 9?",
        "Does task 12 have to come before task 13?",
        "Any reason robot 2 can't go to depot 0?",
        "Has anyone told robot 9 to keep out of task 3?",
        "What if robot 1 avoided depot 0?",
        "I was wondering whether robot 4 may enter depot 2.",
    ],
    Reason.HYPOTHETICAL: [
        "Say we closed depot 2, robot 3 would have to avoid it.",
        "If robot 5 breaks down, robot 6 must not enter depot 1.",
        "Suppose task 8 slips; then task 9 has to wait for task 10.",
        "Robot 4 would need to stay out of depot 3 in that case.",
        "In case robot 7 fails, keep robot 8 away from task 2.",
        "Assuming depot 2 floods, robot 10 must never go there.",
        "Robot 6 must avoid depot 1 if robot 5 is down.",
    ],
    Reason.PREFERENCE: [
        "Ideally robot 4 stays out of depot 3.",
        "Preferably task 6 gets done before task 7.",
        "It would be nice to have robot 2 avoid depot 1.",
        "If possible, keep robot 9 away from task 11.",
        "Robot 3 should avoid depot 2, but it is not a hard requirement.",
        "Robot 5 should try to avoid task 8.",
        "Task 14 before task 15 where possible.",
        "Robot 3 must avoid depot 1, if possible.",
    ],
    Reason.REPORT: [
        "Last night robot 6 scraped the door of depot 2.",
        "Yesterday robot 3 went into depot 1 by mistake.",
        "Robot 7 bumped into the rack at task 4 this morning.",
        "Earlier today robot 2 entered depot 3 without a pallet.",
        "Two days ago task 5 was done before task 6.",
    ],
    Reason.TIME_WINDOW: [
        "Robots 1-3 get new batteries after lunch.",
        "Robots 4 and 5 are being serviced from 15:00 to 17:00.",
        "Depot 2 is closed to robot 7 between 14:00 and 16:00.",
        "Robot 8 must stay out of depot 1 until noon.",
        "Task 9 has to be finished by 14:30.",
        "Robot 11 is scheduled for task 20 at 9am.",
        "Robot 3 must avoid depot 1, but only until 17:00.",
        "Robot 3 must avoid depot 1 for two hours.",
    ],
    Reason.MANNER: [
        "Go slowly through depot 2.",
        "Robot 3 should drive carefully past task 5.",
        "Robots 6 and 7 must slow down near depot 1.",
        "Take it easy around task 12, robot 4.",
        "Robot 10 goes at half speed in depot 3.",
    ],
}


def _safety(robot: int, node: int) -> dict:
    return {"type": "safety", "agent_id": robot, "node_id": node}


def _order(a: int, b: int) -> dict:
    return {"type": "sequential", "predecessor_task_id": a, "successor_task_id": b}


#: Plain rules, each read alone and beside the others as written here.
RULES = {
    "Robot 3 must never enter task 5.": [_safety(3, 9)],
    "Task 4 must be completed before task 9.": [_order(4, 9)],
    "Keep robot 2 out of depot 1.": [_safety(2, 1)],
    "Robots 6 and 7 must avoid depot 3.": [_safety(6, 3), _safety(7, 3)],
    "Task 11 has to wait for task 10.": [_order(10, 11)],
    "Robot 8 is banned from task 20.": [_safety(8, 24)],
    "Do task 1, then task 2, then task 3.": [_order(1, 2), _order(2, 3)],
    "Robot 0 may not go to depot 2.": [_safety(0, 2)],
}
