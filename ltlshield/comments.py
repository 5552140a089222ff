"""Spot's ``/* comments */`` blanked out of a formula's text, lines and columns kept.

:func:`blank_comments` turns each comment into form feeds before lark sees the text (comments
nest, which no regular expression matches), so the positions in an error message are those of
the text as written. It follows Spot's lexer (``scantl.ll``): the stars right after ``/`` belong
to the opening, double-quoted atoms are skipped, and ``\\/*`` is ``or`` then ``*``.
"""

from __future__ import annotations

import functools
import re

from ltlshield.errors import FormulaSyntaxError

__all__ = ["blank_comments"]

# The patterns are compiled on first use (_re): most texts have no comment and no error.
_re = functools.cache(re.compile)

# What the comment scanner looks for outside comments: a quoted atom, the two operators that
# contain a '/' (so "\/*" is "or" then "*", as in Spot), a stray form feed, a comment.
_OUTSIDE = r'"|/\\|\\/|\f|/\*+'
_STRING_REST = r'(?:[^"\\]|\\[\s\S])*"'
# Inside a comment, Spot's lexer rules in their order of precedence (flex's longest match): a
# nested opening, a closing, a '/' with what follows it on its line, stars with what follows
# them, anything else.
_INSIDE = r"(/\*+)|(\*+/)|/[^*\n\r]*|\*+[^*/\n\r]*|[^*/]+"


def blank_comments(text: str) -> str:
    """``text`` with every ``/* comment */`` (they nest) replaced by form feeds, character for
    character, newlines kept: the text lark lexes, with the same lines and columns.

    A form feed already in the text outside a quoted atom becomes a NUL, which no terminal
    accepts: Spot does not take it for whitespace either.

    Raises:
        FormulaSyntaxError: a comment is not closed.

    >>> blank_comments("a /* b /* c */ */ & d").replace("\\f", "~")
    'a ~~~~~~~~~~~~~~~ & d'
    """
    if "/*" not in text and "\f" not in text:
        return text
    out: list[str] = []
    pos = 0
    while (found := _re(_OUTSIDE).search(text, pos)) is not None:
        lexeme = found.group()
        out.append(text[pos : found.start()])
        pos = found.end()
        if lexeme == '"':
            rest = _re(_STRING_REST).match(text, pos)
            if rest is None:  # unclosed: the parser reports it at the quote
                pos = found.start()
                break
            out.append(text[found.start() : rest.end()])
            pos = rest.end()
        elif lexeme == "\f":
            out.append("\0")
        elif lexeme.startswith("/*"):
            pos = _skip_comment(text, found.start(), found.end())
            out.append(re.sub(r"[^\n\r]", "\f", text[found.start() : pos]))
        else:
            out.append(lexeme)
    out.append(text[pos:])
    return "".join(out)


def _skip_comment(text: str, start: int, pos: int) -> int:
    """Where the comment opened at ``start`` (its opening ends at ``pos``) ends."""
    level = 1
    while pos < len(text):
        m = _re(_INSIDE).match(text, pos)
        assert m is not None  # the last alternative matches any character but '*' and '/'
        if m.group(1):
            level += 1
        elif m.group(2):
            level -= 1
            if level == 0:
                return m.end()
        pos = m.end()
    stuck = re.search(r"/\*+/", text[start:])  # an opening that looks like a comment
    hint = (
        f" (as in Spot, the stars right after '/' all belong to the opening, so "
        f"{stuck.group()!r} opens a comment and does not close it: write '/* */')"
        if stuck is not None
        else ""
    )
    line, column = _position(text, start)
    raise FormulaSyntaxError(
        f"unclosed comment: this '/*' has no matching '*/'{hint}",
        text=text,
        line=line,
        column=column,
    )


def _position(text: str, offset: int) -> tuple[int, int]:
    """1-based line and column of ``text[offset]``."""
    line = text.count("\n", 0, offset) + 1
    return line, offset - (text.rfind("\n", 0, offset) + 1) + 1
