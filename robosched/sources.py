"""Where a command's instances come from: the paper's tier seeds, an instance file written by
``robosched gen`` or a benchmark file in the paper's format, with or without their own clauses,
and the clauses of an ltlshield spec file added to every one.

:func:`load_source` is what ``robosched run`` and ``robosched render`` do with their source
options. It takes their values as keywords of the same names, and its errors
(:class:`~robosched.errors.SourceError`) name the options as the command line spells them.

>>> source = load_source(tier=1, ltl=True, limit=2)
>>> len(source.instances), source.label
(2, 'tier 1 (D=3, species=3, robots=9, T=15), LTL 2 safety + 2 sequential')
>>> source.clause_labels[0]
('clauses[0]', 'clauses[1]', 'clauses[2]', 'clauses[3]')
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from robosched.errors import InvalidInstanceError, SourceError

if TYPE_CHECKING:  # loaded when a source is, so that importing the command line stays light
    from robosched.instance import Instance

__all__ = ["Source", "load_source"]


@dataclass(frozen=True, slots=True)
class Source:
    """The instances of a source, and what a report says of them.

    Attributes:
        instances: the instances, in the source's order.
        label: one line that says where they come from (``robosched run`` heads its table with
            it and writes it as the JSON's ``"source"``).
        clause_labels: for each instance, the label of each of its clauses: ``clauses[i]`` for
            the instance's own, then a spec entry's ``name:`` for each clause the spec adds.
    """

    instances: tuple[Instance, ...]
    label: str
    clause_labels: tuple[tuple[str, ...], ...]


def load_source(
    *,
    tier: int | str | None = None,
    instance: str | None = None,
    benchmark: str | None = None,
    ltl: bool = False,
    stress: bool = False,
    spec: str | None = None,
    limit: int | None = None,
) -> Source:
    """The instances of one source, with a spec file's clauses added to each.

    Args:
        tier: one of the paper's tiers, 1-4: its 30 seeds (``--tier``).
        instance: the path of an instance file (``--instance``).
        benchmark: the path of a benchmark file in the paper's format (``--benchmark``).
        ltl: keep the clauses of the tier or the file; without it they are dropped (``--ltl``).
        stress: the tier-4 stress test, 30 + 30 clauses; it needs no ``tier`` (``--stress``).
        spec: the path of an ltlshield spec file whose clauses every instance gets (``--spec``).
        limit: only the first ``limit`` instances, at least 1 (``--instances``); of a tier,
            only that many are generated.

    Raises:
        SourceError: no source or more than one, options that do not go together, or a spec
            file that does not fit the instances (written for other sizes, or naming robots,
            tasks or nodes they lack).
        InvalidInstanceError: an instance or benchmark file that cannot be read or is malformed.
    """
    from robosched.generate import TIERS, generate_instance, load_benchmark, tier_seeds
    from robosched.instance import load_instance

    tier = None if tier is None else str(tier)
    if not (tier or instance or benchmark or stress):
        raise SourceError(
            "say where the instances come from: --tier N, --instance FILE, "
            "--benchmark FILE or --stress"
        )
    if sum(bool(x) for x in (tier, instance, benchmark)) > 1:  # the command line allows one
        raise SourceError("give one of --tier, --instance and --benchmark")
    if stress and tier not in (None, "4"):
        raise SourceError("--stress is the tier-4 stress test; drop --tier or use --tier 4")
    if instance:
        if stress:
            raise SourceError("--stress applies to --tier; an instance file carries its clauses")
        insts = [load_instance(instance)]
        label = f"instance {instance}"
        if not ltl and insts[0].clauses:
            label += " (its clauses ignored: add --ltl)"
            insts = [insts[0].with_clauses(())]
    elif benchmark:
        if stress:
            raise SourceError("--stress applies to --tier")
        insts = load_benchmark(benchmark)
        if not ltl:
            insts = [i.with_clauses(()) for i in insts]
        label = f"benchmark {benchmark}" + (" with its clauses" if ltl else "")
    else:  # a tier, or --stress alone: tier 4 with the stress test's clauses
        name = "stress" if stress else str(tier)
        seeds = tier_seeds(limit if limit is not None else 30)
        insts = [generate_instance(s, tier=name, ltl=ltl) for s in seeds]
        size = TIERS[name]
        label = (
            f"tier {name} (D={size.depots[0]}, species={size.species[0]}, "
            f"robots={size.species[0] * size.robots_per_species[0]}, T={size.tasks[0]})"
        )
        if ltl or stress:
            label += f", LTL {size.safety} safety + {size.sequential} sequential"
    if limit is not None:
        if limit < 1:
            raise SourceError("--instances must be at least 1")
        insts = insts[:limit]
    names: tuple[str, ...] = ()
    if spec:
        insts, names = _add_spec(insts, spec)
        label += f" + spec {spec}"
    labels = tuple(
        (*(f"clauses[{i}]" for i in range(len(inst.clauses) - len(names))), *names)
        for inst in insts
    )
    return Source(tuple(insts), label, labels)


def _add_spec(insts: list[Instance], path: str) -> tuple[list[Instance], tuple[str, ...]]:
    """The instances with a spec file's clauses appended, and the names of its entries."""
    from ltlshield import ClauseError, Environment, read_spec
    from ltlshield.clauses import clause_from_formula

    spec = read_spec(path)
    entries, written_for = spec.entries, spec.environment
    if written_for is not None:
        for inst in insts:
            has = Environment(inst.num_agents, inst.num_tasks, inst.num_depots)
            if has != written_for:
                raise SourceError(
                    f"{path} was written for {written_for.num_agents} robots, "
                    f"{written_for.num_tasks} tasks and {written_for.num_depots} depots, but "
                    f"{_name(inst)} has {has.num_agents}, {has.num_tasks} and {has.num_depots}: "
                    "its node ids would name other places there. Write the rules for these "
                    "instances (nl2ltl translate --instance FILE), or delete the "
                    "file's environment line to enforce its ids as they are"
                )
    extra: list[Any] = []
    for e in entries:
        try:
            extra.append(clause_from_formula(e.formula))
        except ClauseError:
            extra.append(e.formula)  # any other formula over visit/done is enforced as written
    out = []
    for inst in insts:
        try:
            out.append(inst.with_clauses((*inst.clauses, *extra)))
        except InvalidInstanceError as err:
            for entry, clause in zip(entries, extra, strict=True):  # name the entry at fault
                try:
                    inst.with_clauses((*inst.clauses, clause))
                except InvalidInstanceError as one:
                    raise SourceError(
                        f"{path}:{entry.line}: {entry.name}: does not fit {_name(inst)}: "
                        f"{one.reason}"
                    ) from one
            raise SourceError(f"{path}: does not fit {_name(inst)}: {err.reason}") from err
    return out, tuple(e.name for e in entries)


def _name(inst: Instance) -> str:
    return f"instance seed {inst.seed}" if inst.seed is not None else "the instance"
