"""What an episode leaves behind: the recorded schedule and the outcome."""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from robosched.sim.state import EpisodeState

__all__ = ["SLEEP", "EpisodeResult", "Segment"]

#: Segment kinds in a recorded schedule (MOVE, LOAD, UNLOAD are the op codes).
SLEEP = 3


@dataclass(frozen=True, slots=True)
class Segment:
    """One stretch of a robot's schedule (recorded with ``record=True``).

    ``kind`` is MOVE, LOAD, UNLOAD or SLEEP; ``node`` the node it happens at (the destination of a
    MOVE, whose origin is ``origin``); ``cargo``/``amount`` what was loaded, delivered or carried.
    """

    robot: int
    kind: int
    start: float
    end: float
    node: int
    origin: int = -1
    cargo: int = -1
    amount: int = 0


@dataclass(frozen=True, slots=True)
class EpisodeResult:
    """The outcome of one episode.

    Attributes:
        success: every task completed within ``t_max`` and every clause satisfied.
        reason: ``"completed"`` (the success), ``"clauses unmet"`` (every task completed, but
            ``unmet_clauses`` are not satisfied), ``"time limit"`` or ``"deadlock"`` (no robot
            can ever act again).
        makespan: completion time of the last task when every task is completed, ``t_max``
            otherwise.
        end_time: the clock when the episode ended.
        tasks_done / num_tasks: tasks completed.
        travel_distance: summed over robots (counted when a move is decided).
        decisions: policy decisions taken.
        solve_time: wall seconds spent (filled by :func:`robosched.run_episode`).
        ltl_clauses / ltl_satisfied: the instance's clauses and how many the trace satisfies.
        violations: clauses the trace violates (broken by some event, or left unmet at the end,
            such as an ``F`` goal); ``ltl_clauses - ltl_satisfied``.
        unmet_clauses: the positions in the instance's ``clauses`` of those violated clauses.
        completion_times: per task, the time it was completed (nan if never).
        segments: the schedule, if recorded, sorted by start time (then robot). Segments still
            running when the episode ends (the last UNLOAD, robots on their way) extend past
            the makespan, which is the instant of the last task's final UNLOAD decision.
    """

    success: bool
    reason: str
    makespan: float
    end_time: float
    tasks_done: int
    num_tasks: int
    travel_distance: float
    decisions: int
    ltl_clauses: int
    ltl_satisfied: int
    violations: int
    unmet_clauses: tuple[int, ...] = ()
    completion_times: tuple[float, ...] = field(repr=False, default=())
    segments: tuple[Segment, ...] = field(repr=False, default=())
    solve_time: float = 0.0

    @property
    def task_completion_rate(self) -> float:
        return self.tasks_done / self.num_tasks if self.num_tasks else 1.0

    @property
    def ltl_satisfaction_rate(self) -> float:
        return self.ltl_satisfied / self.ltl_clauses if self.ltl_clauses else 1.0

    def to_dict(self) -> dict[str, Any]:
        return {
            "success": self.success,
            "reason": self.reason,
            "makespan": self.makespan,
            "end_time": self.end_time,
            "tasks_done": self.tasks_done,
            "num_tasks": self.num_tasks,
            "task_completion_rate": self.task_completion_rate,
            "travel_distance": self.travel_distance,
            "decisions": self.decisions,
            "solve_time": self.solve_time,
            "ltl_clauses": self.ltl_clauses,
            "ltl_satisfied": self.ltl_satisfied,
            "ltl_satisfaction_rate": self.ltl_satisfaction_rate,
            "violations": self.violations,
            "unmet_clauses": list(self.unmet_clauses),
        }

    @classmethod
    def of_episode(
        cls,
        s: EpisodeState,
        verdicts: Mapping[int, Any],
        *,
        t_max: float,
        segments: Iterable[Segment] = (),
    ) -> EpisodeResult:
        """The outcome of the ended episode in state ``s``, given every clause's verdict (by
        position in the instance's clauses) and the recorded schedule."""
        unmet = tuple(i for i in range(len(verdicts)) if not verdicts[i].satisfied)
        completed = s.reason == "completed"
        return cls(
            success=completed and not unmet,
            reason="clauses unmet" if completed and unmet else s.reason,
            makespan=s.time if completed else t_max,
            end_time=s.time,
            tasks_done=s.tasks_done,
            num_tasks=len(s.completion),
            travel_distance=s.travel,
            decisions=s.decisions,
            ltl_clauses=len(verdicts),
            ltl_satisfied=len(verdicts) - len(unmet),
            violations=len(unmet),
            unmet_clauses=unmet,
            completion_times=tuple(s.completion),
            segments=tuple(sorted(segments, key=lambda g: (g.start, g.robot, g.end))),
        )

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> EpisodeResult:
        """The result back from :meth:`to_dict` (without the schedule and completion times,
        which it does not hold); extra keys are ignored."""
        return cls(
            **{name: data[name] for name in _RESULT_FIELDS},
            unmet_clauses=tuple(data.get("unmet_clauses", ())),
            solve_time=float(data.get("solve_time", 0.0)),
        )


#: The fields :meth:`EpisodeResult.to_dict` writes that the constructor takes back.
_RESULT_FIELDS = (
    "success", "reason", "makespan", "end_time", "tasks_done", "num_tasks", "travel_distance",
    "decisions", "ltl_clauses", "ltl_satisfied", "violations",
)  # fmt: skip
