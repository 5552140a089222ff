"""ltlshield (bootstrap)."""
