"""Accessors of the rows the corpus generator writes, shared by the corpus tests (their fixtures
``corpus`` and ``tests_splits`` are in ``tests/conftest.py``)."""

from __future__ import annotations

import json

from nl2ltl.schema import parse_user_message

__all__ = ["all_rows", "answer_of", "env_of", "text_of"]


def text_of(row):
    return parse_user_message(row["messages"][1]["content"])[0]


def env_of(row):
    return parse_user_message(row["messages"][1]["content"])[1]


def answer_of(row):
    return json.loads(row["messages"][2]["content"])


def all_rows(corpus):
    return [row for _, rows in corpus.values() for row in rows]
