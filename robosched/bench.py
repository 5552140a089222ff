"""``robosched bench``: the paper's Tables III (no clauses), IV (clauses) and V (stress).

Every (table, tier, seed, method, budget) is one *job*: the instance is generated from its tier
seed, the method solves it, and its plan is scored in the shielded simulator. Jobs run in worker
processes; each finished job is appended at once to a JSONL results file, so an interrupted
bench (Ctrl-C, a killed session) loses nothing, and running it again skips what is already there.
The search methods get the paper's budgets (30/60/120/240 s on tiers 1-4, 240 s for stress)
times ``budget_scale``. The lower bound (:mod:`robosched.bounds`) is the pseudo-method ``bound``.
A bench writes where :func:`outputs` says: a folder of the user's (``runs/bench`` by default),
or, only when asked, the tracked files of this checkout's ``docs/``. The tables, the plot and
the report's section are :mod:`robosched.benchreport`'s.

>>> jobs = make_jobs(tables=("V",), methods=("greedy", "rollout"), seeds=2, budget_scale=0.1)
>>> [(j.tier, j.method, j.budget) for j in jobs][:2], len(jobs)
([('stress', 'greedy', None), ('stress', 'rollout', 24.0)], 4)
"""

from __future__ import annotations

import contextlib
import functools
import hashlib
import json
import multiprocessing
import os
import signal
import tempfile
import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from robosched.generate import generate_instance, tier_seeds
from robosched.methods import available_methods, get_method
from robosched.methods.budget import PAPER_BUDGETS
from robosched.sim import Params

__all__ = [
    "BOUND",
    "DEFAULT_OUT",
    "TABLES",
    "Job",
    "Outputs",
    "load_results",
    "make_jobs",
    "outputs",
    "run_job",
    "run_jobs",
]


#: The paper's tables: name -> (title, ((tier, with clauses), ...)).
TABLES: dict[str, tuple[str, tuple[tuple[str, bool], ...]]] = {
    "III": ("Table III: no clauses", tuple((t, False) for t in "1234")),
    "IV": ("Table IV: with the tier's clauses", tuple((t, True) for t in "1234")),
    "V": ("Table V: stress test (tier 4, 30 safety + 30 sequential)", (("stress", True),)),
}
#: The pseudo-method that records the instance's makespan lower bound.
BOUND = "bound"


def unbudgeted_names() -> frozenset[str]:
    """The methods that take no budget: the bound, and every registered method that says so;
    an unknown name counts as budgeted, as its records say. Each call reads the registry, so
    callers take the set once, not once per record or job."""
    return frozenset({BOUND}) | {n for n, m in available_methods().items() if not m.budgeted}


#: Where a bench writes unless told: a folder of the current directory, which git ignores
#: (``runs/`` holds this project's runs), never the package's sources or its docs.
DEFAULT_OUT = Path("runs", "bench")
#: The checkout that this package was imported from: its docs are rewritten on request only.
_CHECKOUT = Path(__file__).resolve().parents[1]


@dataclass(frozen=True, slots=True)
class Job:
    """One instance solved by one method; ``budget`` None for methods that take none."""

    table: str
    tier: str
    ltl: bool
    seed: int
    method: str
    budget: float | None

    @property
    def key(self) -> tuple[str, str, int, str, float | None]:
        return (self.table, self.tier, self.seed, self.method, self.budget)


def make_jobs(
    *,
    tables: Sequence[str] = ("III", "IV", "V"),
    methods: Sequence[str] = ("greedy", "ga", "avnr", "ortools", BOUND),
    seeds: int = 30,
    budget_scale: float = 1.0,
) -> list[Job]:
    """The jobs of a bench, instance by instance (every method of an instance together)."""
    for t in tables:
        if t not in TABLES:
            raise ValueError(f"unknown table {t!r}; choose from {', '.join(TABLES)}")
    known = set(available_methods()) | {BOUND}
    for m in methods:
        if m not in known:
            raise ValueError(f"unknown method {m!r}; available: {', '.join(sorted(known))}")
    if isinstance(seeds, bool) or not isinstance(seeds, int) or not 1 <= seeds <= 30:
        raise ValueError(f"seeds must be an int in 1..30 (the paper's tier seeds), got {seeds!r}")
    if isinstance(budget_scale, bool) or not budget_scale > 0:
        raise ValueError(f"budget_scale must be a positive number, got {budget_scale!r}")
    unbudgeted = unbudgeted_names()
    out = []
    for t in tables:
        for tier, ltl in TABLES[t][1]:
            budget = round(PAPER_BUDGETS[tier] * budget_scale, 6)
            for seed in tier_seeds(seeds):
                for m in methods:
                    b = None if m in unbudgeted else budget
                    out.append(Job(t, tier, ltl, int(seed), m, b))
    return out


@dataclass(frozen=True, slots=True)
class Outputs:
    """The files of a bench: its finished jobs, the tables and the plot.

    Attributes:
        results: JSONL, one finished job a line; the next bench on it resumes from it.
        report: markdown; the bench rewrites its section between the bench markers.
        plot: PNG of the makespans.
    """

    results: Path
    report: Path
    plot: Path


def outputs(out: str | Path | None = None, *, update_docs: bool = False) -> Outputs:
    """Where a bench writes: ``results.jsonl``, ``results.md`` and ``makespan.png`` in the folder
    ``out`` (default :data:`DEFAULT_OUT`), or, with ``update_docs``, the tracked files of the
    checkout this package comes from (``docs/bench/results.jsonl``, the bench section of
    ``docs/results.md``, ``docs/bench_makespan.png``). Nothing is created or read here.

    >>> outputs("my-bench").report.as_posix()
    'my-bench/results.md'
    """
    if update_docs:
        if out is not None:
            raise ValueError("a bench writes either into a folder or into the docs, not both")
        docs = _CHECKOUT / "docs"
        if not (docs / "results.md").is_file():
            raise ValueError(
                f"no docs/results.md in {_CHECKOUT}: the docs are rewritten only in a checkout "
                "of the repository (an installed package has none)"
            )
        return Outputs(
            docs / "bench" / "results.jsonl", docs / "results.md", docs / "bench_makespan.png"
        )
    folder = Path(out) if out is not None else DEFAULT_OUT
    return Outputs(folder / "results.jsonl", folder / "results.md", folder / "makespan.png")


def run_job(job: Job) -> dict[str, Any]:
    """Solve one job; a JSON-ready record (the job's fields and the episode's metrics)."""
    inst = generate_instance(job.seed, job.tier, ltl=job.ltl)
    params = Params()
    record: dict[str, Any] = asdict(job)
    if job.method == BOUND:
        from robosched.bounds import lower_bound

        bound = lower_bound(inst, params=params)
        record.update(makespan=bound.value, success=True, parts=dict(bound.parts))
        return record
    res = get_method(job.method).solve(inst, params=params, seed=None, budget=job.budget)
    record.update(res.to_dict())
    return record


def _ignore_sigint() -> None:
    """Workers leave Ctrl-C to the main process, which stops them (no worker tracebacks)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def load_results(path: str | Path) -> dict[tuple[Any, ...], dict[str, Any]]:
    """The records of a results file by job key (later lines win; a torn last line is skipped)."""
    return _records(_read(Path(path)))


def _read(path: Path) -> bytes:
    return path.read_bytes() if path.exists() else b""


def _records(data: bytes) -> dict[tuple[Any, ...], dict[str, Any]]:
    unbudgeted = unbudgeted_names()
    out: dict[tuple[Any, ...], dict[str, Any]] = {}
    for line in data.decode("utf-8", errors="replace").splitlines():
        try:
            rec = json.loads(line)
        except json.JSONDecodeError:
            continue
        if rec["method"] in unbudgeted:  # (older files gave the bound a budget it ignores)
            rec["budget"] = None
        out[(rec["table"], rec["tier"], rec["seed"], rec["method"], rec["budget"])] = rec
    return out


def _finished_since(path: Path, offset: int, job: Job) -> bool:
    """Whether a record of ``job`` was appended to ``path`` after its first ``offset`` bytes.
    Only the lines that name the job's seed (as ``keep`` writes them) are parsed, so a check
    costs a read of the file's tail, not a parse of it."""
    with path.open("rb") as f:
        f.seek(offset)
        tail = f.read()
    needle = f'"seed": {job.seed},'.encode()
    return job.key in _records(b"\n".join(x for x in tail.splitlines() if needle in x))


class _Claims:
    """Which jobs of one results file some live process is running now: one file per job in a
    folder of the temporary directory (shared by the processes of this machine), holding the
    runner's pid. A claim whose process is gone is taken over; the folder is removed when it
    is empty."""

    def __init__(self, results: Path) -> None:
        digest = hashlib.sha1(str(results.resolve()).encode()).hexdigest()[:16]
        self.dir = Path(tempfile.gettempdir()) / f"robosched-bench-{digest}"

    def _file(self, job: Job) -> Path:
        return self.dir / hashlib.sha1(repr(job.key).encode()).hexdigest()[:20]

    def take(self, job: Job, *, owner: int) -> bool:
        """Claim ``job`` for the bench process ``owner``; False when another live process
        holds it."""
        f = self._file(job)
        for _ in range(3):  # another process may remove the empty folder in between
            self.dir.mkdir(exist_ok=True)
            try:
                fd = os.open(f, os.O_CREAT | os.O_EXCL | os.O_WRONLY)
                break
            except FileNotFoundError:
                continue
            except FileExistsError:
                fd = -1
                break
        else:
            raise OSError(f"bench: cannot create the claim file {f}")
        if fd < 0:
            if not self._stale(f, owner):
                return False
            f.write_text(str(owner))
            return True
        with os.fdopen(fd, "w") as out:
            out.write(str(owner))
        return True

    @staticmethod
    def _stale(f: Path, owner: int) -> bool:
        """Whether the claim ``f`` may be taken over by ``owner``: its process is gone (or is
        ``owner``), or it has held no pid for a minute (a claimer killed between creating and
        writing it)."""
        try:
            text, age = f.read_text().strip(), time.time() - f.stat().st_mtime
        except OSError:
            return True
        if not text.isdigit():  # being written just now, or left half written long ago
            return age > 60
        pid = int(text)
        if pid == owner:
            return True
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            return True
        except PermissionError:
            return False
        return False

    def release(self, job: Job) -> None:
        self._file(job).unlink(missing_ok=True)
        self._remove_if_empty()

    def release_all(self, owner: int) -> None:
        """Drop every claim of ``owner`` (the jobs its workers abandoned when it stopped)."""
        for f in self.dir.glob("*") if self.dir.exists() else ():
            with contextlib.suppress(OSError):
                if f.read_text().strip() == str(owner):
                    f.unlink()
        self._remove_if_empty()

    def _remove_if_empty(self) -> None:
        with contextlib.suppress(OSError):  # other claims are in it (or it is gone already)
            self.dir.rmdir()


def _run_unless_elsewhere(
    job: Job, *, results: Path, start: int, owner: int
) -> tuple[Job, dict[str, Any] | None]:
    """Run ``job`` for the bench process ``owner``, unless another process is running it (its
    claim) or has finished it since ``results`` was ``start`` bytes long: then ``(job, None)``.
    The claim is taken before the file is read, and the other process appends its record
    before it releases its claim, so a job cannot slip between the two checks. ``owner``
    releases the claim once it has kept the record."""
    claims = _Claims(results)
    if not claims.take(job, owner=owner):
        return job, None
    if _finished_since(results, start, job):
        claims.release(job)
        return job, None
    return job, run_job(job)


def run_jobs(
    jobs: Iterable[Job],
    *,
    results: str | Path,
    workers: int = 1,
    progress: Callable[[Job, dict[str, Any]], None] | None = None,
    elsewhere: Callable[[Job], None] | None = None,
) -> int:
    """Run the jobs not yet in ``results`` (appending each record as it finishes); returns how
    many ran. Ctrl-C stops at once and keeps every finished job (KeyboardInterrupt re-raised).

    Several bench processes, each with any number of workers, may share one results file and
    the same tables: before each job, a worker claims it (a claim file in the temporary
    directory, removed when the job is kept) and reads what other processes have appended to
    ``results`` since this run started; a job another live process has claimed or finished is
    left to it. ``progress(job, record)`` is called for each job this process keeps,
    ``elsewhere(job)`` for each it leaves to another process (finished there meanwhile, or
    being run there now), so that together they count every job."""
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise ValueError(f"workers must be an int >= 1, got {workers!r}")
    path = Path(results)
    path.parent.mkdir(parents=True, exist_ok=True)
    data = _read(path)
    done = _records(data)
    todo = [j for j in jobs if j.key not in done]
    claims, owner = _Claims(path), os.getpid()
    run = functools.partial(_run_unless_elsewhere, results=path, start=len(data), owner=owner)
    ran = 0
    with path.open("a", encoding="utf-8") as out:

        def keep(job: Job, rec: dict[str, Any] | None) -> None:
            nonlocal ran
            if rec is None:
                if elsewhere is not None:
                    elsewhere(job)
                return
            out.write(json.dumps(rec) + "\n")
            out.flush()
            os.fsync(out.fileno())
            claims.release(job)  # after the record is in the file (see _run_unless_elsewhere)
            ran += 1
            if progress is not None:
                progress(job, rec)

        try:
            if workers == 1:
                for job in todo:
                    keep(*run(job))
                return ran
            ctx = multiprocessing.get_context("fork")
            pool = ctx.Pool(workers, initializer=_ignore_sigint, maxtasksperchild=50)
            try:
                for job, rec in pool.imap_unordered(run, todo):
                    keep(job, rec)
            except BaseException:
                pool.terminate()  # running jobs are abandoned; finished ones are already kept
                raise
            pool.close()
            pool.join()
        finally:
            claims.release_all(owner)
    return ran
