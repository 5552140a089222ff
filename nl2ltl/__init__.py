"""nl2ltl: operators' rules in plain English to ltlshield clauses (not built yet; see issue 4)."""

__all__: list[str] = []
