"""Fixtures shared by the test modules: the corpus generator's rows, made once per session, and
the peer tool's parser."""

from __future__ import annotations

import json

import pytest

from nl2ltl.corpus import generate_rows, write_corpus


@pytest.fixture(scope="session")
def corpus(tmp_path_factory):
    """A small corpus as written to disk: split -> (path, rows)."""
    folder = tmp_path_factory.mktemp("corpus")
    paths = write_corpus(folder, seed=7, train=600, simple=200, hard=200)
    out = {}
    for split, path in paths.items():
        with path.open(encoding="utf-8") as fh:
            out[split] = (path, [json.loads(line) for line in fh])
    return out


@pytest.fixture(scope="session")
def tests_splits():
    """Larger simple and hard splits, for shares and rare cases."""
    return {split: generate_rows(seed=11, split=split, count=1000) for split in ("simple", "hard")}


@pytest.fixture(scope="module")
def peer_parser():
    """ltlf2dfa's parser (building it takes tens of milliseconds, so once per module). The
    modules that use it skip themselves where ltlf2dfa or MONA is missing."""
    return pytest.importorskip("ltlf2dfa.parser.ltlf").LTLfParser()
