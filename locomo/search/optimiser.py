"""The optimiser fallback (search.optimiser_replays): a cross-entropy optimiser (CEM) over the
search's own keyframes, judged by the search's robust acceptance.

Where the depth-first searches find no motion, this looks for one off their lattice: the leg
pitch angles (hip, knee, ankle, the same on both legs) at the search's level times are free
within the joint limits, every other joint stays at the seated start, the last keyframe is the
standing target. Each candidate is replayed whole and scored from the success test's margins;
the first one the robust acceptance accepts is the motion. Every replay costs one node.

Why (docs/paper1.md, "Why the search misses the probe's motion"): the motions this finds in the
map cells the searches miss keep every prefix within the segment tests, but lie off the
search's 15 deg lattice (the nearest lattice motion falls or slides) and rank far behind the
16 tries per node. Its settings (start mean: the seated legs held at every level; 16 samples,
4 elites with the best so far among them, sigma 20 deg, smoothing 0.7 on the mean and 0.5 on
sigma, sigma kept at least 2 % of each joint's range) were chosen on paper 1's chair_120 only,
as docs/scripts/map_feasibility.py, which runs it as a probe.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from locomo.episodes import ReplayOutcome
from locomo.motions.standup import StandupSuccessConfig
from locomo.search.acceptance import RobustAcceptance

Motion = list[tuple[float, np.ndarray]]  # keyframes: (time s, full joint vector rad)
# The penalty of a failed replay that no margin measures (e.g. a hand touching at the end): it
# keeps every failure above every success (score 0).
FAILED_FLOOR = 0.1
POPULATION = 16
ELITES = 4
SIGMA_DEG = 20.0
# next mean = MEAN_KEPT x mean + MEAN_SMOOTHING x the elites' mean (sigma likewise); written
# out, not as 1 - x, which is not 0.3 in floats
MEAN_KEPT, MEAN_SMOOTHING = 0.3, 0.7
SIGMA_KEPT, SIGMA_SMOOTHING = 0.5, 0.5
SIGMA_FLOOR_SHARE = 0.02  # of each joint's range: sigma never collapses onto the first elites


@dataclass(frozen=True)
class KeyframeSpace:
    """The motions the optimiser searches: from `start_q` through free leg pitch keyframes at
    `times_s` to `target_q` at `duration_s` (full joint vectors, rad); `legs` (3, 2) are the
    hip, knee and ankle pitch indices of both legs, limited to lower_rad..upper_rad (3,)."""

    start_q: np.ndarray
    target_q: np.ndarray
    legs: np.ndarray
    lower_rad: np.ndarray
    upper_rad: np.ndarray
    times_s: np.ndarray
    duration_s: float

    def keyframes(self, x_rad: np.ndarray) -> Motion:
        """The motion of a parameter vector: (n_free, 3) leg pitch angles, clipped to the joint
        limits as the search clips its candidates, from seated to the standing target."""
        if np.shape(x_rad) not in ((len(self.times_s), 3), (3 * len(self.times_s),)):
            raise ValueError(f"motion parameters of shape {np.shape(x_rad)}: the space needs "
                             f"({len(self.times_s)}, 3) leg pitch angles (rad)")
        legs = np.clip(np.asarray(x_rad).reshape(len(self.times_s), 3), self.lower_rad,
                       self.upper_rad)
        frames = [(0.0, self.start_q.copy())]
        for t_s, angles in zip(self.times_s, legs, strict=True):
            q = self.start_q.copy()
            for k in range(3):
                q[self.legs[k]] = angles[k]
            frames.append((float(t_s), q))
        return [*frames, (self.duration_s, self.target_q.copy())]

    def held(self) -> np.ndarray:
        """The seated leg angles at every free keyframe: the robot rises in the last segment."""
        seated = np.array([self.start_q[self.legs[k, 0]] for k in range(3)])
        return np.stack([seated] * len(self.times_s))


def penalty(outcome: ReplayOutcome, test: StandupSuccessConfig, slip_limit_mm: float,
            max_flight_ticks: int | None, total_ticks: int) -> float:
    """0 for a replay that passes the success test (and the nominal margins, where given),
    else how far it failed, from the test's margins: a fall by how early it fell (a rise that
    falls late is nearer success than one that falls at once), plus the final hip height short
    of the test's fraction, the final trunk pitch and roll beyond upright, the feet's slip beyond
    `slip_limit_mm`, the ticks with both feet off beyond `max_flight_ticks`."""
    m = outcome.margins
    if not m:  # unstable from its first tick: nothing measured
        return 5.0
    score = 0.0
    if outcome.reason.startswith("fell"):
        score += 1.0 + 2.0 * (1.0 - outcome.ticks_played / total_ticks)
    elif outcome.reason == "sim_unstable":
        score += 4.0
    score += max(0.0, test.hip_height_fraction - m["hip_height_ratio"]) \
        / (1 - test.hip_height_fraction)
    for angle in ("final_trunk_pitch_deg", "final_trunk_roll_deg"):
        score += max(0.0, abs(m[angle]) - test.upright_deg) / test.upright_deg
    # a 0 mm limit is scaled as 1 mm (no division by zero)
    score += max(0.0, m["max_foot_slip_mm"] - slip_limit_mm) / max(slip_limit_mm, 1.0)
    if max_flight_ticks is not None:
        score += min(1.0, max(0, m["both_feet_off_ticks"] - max_flight_ticks) / 20)
    passed = outcome.success and m["max_foot_slip_mm"] <= slip_limit_mm \
        and (max_flight_ticks is None or m["both_feet_off_ticks"] <= max_flight_ticks)
    return 0.0 if passed else max(score, FAILED_FLOOR)


@dataclass
class Scored:
    """One candidate's score and what its acceptance replays did."""

    score: float
    accepted: bool
    nominal: bool
    worlds_passed: int  # acceptance worlds passed (in order, stopping at the first failure)
    outcomes: list[dict[str, Any]]


def score(acceptance: RobustAcceptance, keyframes: Motion, allowed: int | None = None
          ) -> Scored:
    """The robust acceptance of the motion (its replays, in order, stopping at the first
    failure, and after `allowed` replays if given), scored: 0 if accepted; else, with W
    acceptance worlds and k passed, W - k - 1 plus the failing world's penalty (at most 1) if
    the nominal replay passed, W plus the nominal penalty if not. Lower is better: every nominal
    pass beats every nominal failure. A motion cut off by `allowed` before a replay failed
    scores as if the next world had failed at once (penalty 1). `outcomes`: one per replay run."""
    if allowed is not None and allowed < 1:
        raise ValueError(f"score: allowed {allowed} must be >= 1 (the nominal replay)")
    seen: list[ReplayOutcome] = []
    n_worlds = len(acceptance.perturbations)
    test = acceptance.task.success
    total_ticks = round((keyframes[-1][0] + acceptance.settle_s)
                        / acceptance.task.robot.control_dt_s)
    checks: list[bool] = []
    for check in acceptance.replays(keyframes):
        if allowed is not None and len(checks) >= allowed:
            break
        checks.append(check())
        assert acceptance.last_outcome is not None  # set by the replay just checked
        seen.append(acceptance.last_outcome)
        if not checks[-1]:  # the acceptance's own order: a failed replay ends it
            break
    outcomes = [o.as_dict() | {"ticks": o.ticks_played} for o in seen]
    if all(checks) and len(checks) == n_worlds + 1:
        return Scored(0.0, True, True, n_worlds, outcomes)
    margins = acceptance.nominal
    if not checks[0]:
        slip_limit_mm = math.inf if margins.max_foot_slip_mm is None \
            else margins.max_foot_slip_mm
        nominal = penalty(seen[0], test, slip_limit_mm, margins.max_both_feet_off_ticks,
                          total_ticks)
        return Scored(n_worlds + nominal, False, False, 0, outcomes)
    if checks[-1]:  # cut off by `allowed`, every replay so far passed
        passed = len(checks) - 1
        return Scored(n_worlds - passed - 1 + 1.0, False, True, passed, outcomes)
    passed = len(checks) - 2
    world = penalty(seen[-1], test, test.max_foot_slip_mm, None, total_ticks)
    return Scored(n_worlds - passed - 1 + min(world, 1.0), False, True, passed, outcomes)


@dataclass
class CemRun:
    """What a CEM run did: its best motion and the replays it cost."""

    best_score: float
    best_x: np.ndarray  # (n_free, 3) leg pitch angles, rad
    best: Scored
    replays: int

    @property
    def accepted(self) -> bool:
        return self.best.accepted


IterationLog = Callable[[int, list[tuple[float, np.ndarray, Scored]], float, np.ndarray, int],
                        None]


def cem(space: KeyframeSpace, acceptance: RobustAcceptance, max_replays: int, seed: int,
        iterations: int | None = None, mean: np.ndarray | None = None,
        population: int = POPULATION, elites: int = ELITES, sigma_deg: float = SIGMA_DEG,
        on_iteration: IterationLog | None = None) -> CemRun:
    """Cross-entropy search from `mean` (default: space.held()); stops at the first accepted
    motion, after `iterations` (None: no limit) or once `max_replays` whole-motion replays are
    spent (never more: the last candidate's acceptance is cut there). `on_iteration(iteration,
    scored, best score, sigma, replays)` after each iteration (a probe's log)."""
    if (iterations is not None and iterations < 1) or max_replays < 1 or population < 2 \
            or not 1 <= elites <= population or not sigma_deg > 0:
        raise ValueError(f"cem: iterations {iterations} and max_replays {max_replays} must be "
                         f">= 1, population {population} >= 2, elites {elites} in 1..population,"
                         f" sigma_deg {sigma_deg} > 0")
    rng = np.random.default_rng(seed)
    mean = space.held() if mean is None else np.asarray(mean, dtype=float)
    sigma = np.full_like(mean, math.radians(sigma_deg))
    span = (space.upper_rad - space.lower_rad)[None, :]
    best: tuple[float, np.ndarray, Scored] | None = None
    replays = 0
    for iteration in itertools.count():
        if iterations is not None and iteration >= iterations:
            break
        samples = [mean.copy()] + [mean + sigma * rng.standard_normal(mean.shape)
                                   for _ in range(population - 1)]
        samples = [np.clip(x, space.lower_rad, space.upper_rad) for x in samples]
        scored: list[tuple[float, np.ndarray, Scored]] = []
        for x in samples:
            result = score(acceptance, space.keyframes(x), max_replays - replays)
            replays += len(result.outcomes)
            scored.append((result.score, x, result))
            if best is None or result.score < best[0]:
                best = (result.score, x, result)
            if result.accepted or replays >= max_replays:
                break
        assert best is not None  # max_replays >= 1 scores the first candidate
        if on_iteration is not None and scored:
            on_iteration(iteration, scored, best[0], sigma, replays)
        if best[2].accepted or replays >= max_replays:
            break
        # elitist: the best motion so far competes with this iteration's for the elites
        pool = [*scored, best] if not any(x is best[1] for _, x, _ in scored) else scored
        order = np.argsort([s for s, _, _ in pool], kind="stable")[:elites]
        chosen = np.stack([pool[i][1] for i in order])
        mean = MEAN_KEPT * mean + MEAN_SMOOTHING * chosen.mean(axis=0)
        sigma = np.maximum(SIGMA_KEPT * sigma + SIGMA_SMOOTHING * chosen.std(axis=0),
                           SIGMA_FLOOR_SHARE * span)
    return CemRun(best[0], best[1], best[2], replays)
