"""robosched: the paper's multi-robot logistics simulator and schedulers (not built yet; issue 3).

The package is not called ``sched``: that is a standard-library module, which would shadow it.
"""

__all__: list[str] = []
