"""Remake ``grammar/ltl.lalr``, the parser table ``ltlshield.parse`` loads instead of analysing
``ltl.lark`` at every start (a few tenths of a second). Run it after editing the grammar:

    python grammar/build_parser.py

A test fails while the table is stale; without a current table the parser is still built from
the grammar, only more slowly.
"""

from __future__ import annotations

from pathlib import Path

from ltlshield.parse import parser_table

if __name__ == "__main__":
    out = Path(__file__).resolve().parent / "ltl.lalr"
    out.write_bytes(parser_table())
    print(f"wrote {out} ({out.stat().st_size:,} bytes)")
