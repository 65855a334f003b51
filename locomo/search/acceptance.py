"""Robust acceptance of a whole stand-up motion found by the search.

A complete path is accepted only if its motion passes the shared success test nominally, meets
the search's stricter nominal margins (foot slip, ticks with both feet off the floor), and
passes the success test again in every world of the perturbation suite's acceptance set. The
replays run in order and stop at the first failure; each one costs the search a node.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import AbstractContextManager
from dataclasses import dataclass, field, replace

import numpy as np

from locomo.episodes import Keyframes, ReplayOutcome, StandupTask, perturbed_task, replay_standup
from locomo.motions.standup import both_feet_off
from locomo.search.observers import Observers
from locomo.sim.clock import timed
from locomo.sim.perturb import Perturbation

ReplayObserver = Callable[[StandupTask, ReplayOutcome], None]
_replays: Observers[[StandupTask, ReplayOutcome]] = Observers()


def observed_replays(observer: ReplayObserver) -> AbstractContextManager[None]:
    """Within the block, observer(task, outcome) after every acceptance replay this process
    runs (a diagnosis listing them: docs/scripts/search_memo_sharing.py); other processes'
    replays are not seen."""
    return _replays.observing(observer)


@dataclass(frozen=True)
class NominalMargins:
    """Limits on the nominal replay beyond the shared success test (None = no limit)."""

    max_foot_slip_mm: float | None = None
    max_both_feet_off_ticks: int | None = None

    def hold(self, outcome: ReplayOutcome) -> bool:
        m = outcome.margins
        return self._broken(m["max_foot_slip_mm"], m["both_feet_off_ticks"]) is None

    def broken_by(self, values: dict[str, np.ndarray], start_xy_m: tuple[float, float],
                  lowest_sole_m: np.ndarray) -> str | None:
        """The limit ("slip" or "flight") a stretch of a motion (per-tick stability values,
        and the lower sole's height above the floor) already breaks: the search prunes such a
        segment, since no motion
        through it can be accepted. With a tick limit above 0 a stretch only shows
        ticks, not the path's total, so only 0 is a limit a segment can decide. None: within."""
        slip_mm = 1000 * np.hypot(values["feet_x_m"] - start_xy_m[0],
                                  values["feet_y_m"] - start_xy_m[1]).max()
        flight = int(both_feet_off(lowest_sole_m).sum())
        if self.max_both_feet_off_ticks not in (None, 0):
            flight = 0
        return self._broken(slip_mm, flight)

    def slip_breaks(self, slip_m: float) -> bool:
        """Whether one tick's foot slip (m) already breaks the slip limit: broken_by's test on
        that tick alone (x1000 keeps the order of floats, so a tick beyond it makes the
        stretch's maximum beyond it too)."""
        return self.max_foot_slip_mm is not None and 1000 * slip_m > self.max_foot_slip_mm

    def _broken(self, slip_mm: float, airborne_ticks: int) -> str | None:
        if self.max_foot_slip_mm is not None and slip_mm > self.max_foot_slip_mm:
            return "slip"
        if self.max_both_feet_off_ticks is not None \
                and airborne_ticks > self.max_both_feet_off_ticks:
            return "flight"
        return None


@dataclass
class RobustAcceptance:
    """The acceptance test of one search: `task` is the nominal episode (its keyframes and
    duration are replaced by each motion tested, which then rests `settle_s`), `perturbations`
    the acceptance set."""

    task: StandupTask
    settle_s: float
    perturbations: tuple[Perturbation, ...] = ()
    nominal: NominalMargins = field(default_factory=NominalMargins)
    # The replays so far (the cost of robustness): their wall time and their thread CPU time
    # (the search's cost.replay_cpu_s); _timed is their one timer.
    spent_s: float = 0.0
    spent_cpu_s: float = 0.0
    # The outcome of the latest replay (a check's verdict is a bool; the optimiser scores
    # the margins behind it)
    last_outcome: ReplayOutcome | None = None
    _worlds: dict[int, StandupTask] = field(default_factory=dict)

    def replays(self, keyframes: list[tuple[float, np.ndarray]]) -> Iterator[Callable[[], bool]]:
        """One check per replay, nominal first: call each (after paying for it) until one
        fails."""
        motion = _frozen(keyframes)
        duration_s = keyframes[-1][0] + self.settle_s
        nominal = replace(self.task, keyframes=motion, duration_s=duration_s)

        def check_nominal() -> bool:
            outcome = self._timed(nominal)
            return outcome.success and self.nominal.hold(outcome)

        yield check_nominal
        for k in range(len(self.perturbations)):
            yield lambda k=k: self._timed(replace(self._world(k), keyframes=motion,
                                                  duration_s=duration_s)).success

    def _timed(self, task: StandupTask) -> ReplayOutcome:
        # a fall decides: stop there
        outcome, wall_s, cpu_s = timed(lambda: replay_standup(task, stop_at_fall=True))
        self.spent_s += wall_s
        self.spent_cpu_s += cpu_s
        self.last_outcome = outcome
        _replays.notify(task, outcome)
        return outcome

    def _world(self, k: int) -> StandupTask:
        if k not in self._worlds:  # the perturbed world's standing height, once per search
            self._worlds[k] = perturbed_task(self.task, self.perturbations[k])
        return self._worlds[k]


def _frozen(keyframes: list[tuple[float, np.ndarray]]) -> Keyframes:
    return tuple((float(t), tuple(np.asarray(q, dtype=float).tolist())) for t, q in keyframes)
