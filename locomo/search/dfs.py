"""Guidepost-tracking depth-first search in joint space (paper 1 Fig. 4).

The search builds a stand-up motion as keyframes, one search level per `step_ms` (and, with
`library_levels`, one at each of the library motions' own keyframe times: level_times_ms): a
node holds its time, its keyframe posture, the simulator state reached there, the stability
values, its subgoal (the next guidepost) and its parent. Children are keyframes one level later:
the training library's keyframes (retargeted to this environment, ordered by how close the COM
each motion is expected to reach passes the guideposts still ahead) and joint-angle changes of
k * step_deg per step_ms of the level's duration (|k| <= reach) of the leg pitch joints (ordered
by a planted-feet kinematic prediction of their COM, once the pelvis has left the seat). A child
is simulated; one that falls, slips, or strays farther from the standing COM than any successful
training motion did is pruned; one whose stability values break the guidepost due at its time is
refined towards the box by local descent, then pruned if it still misses, and the search
backtracks. The last level is the standing target
itself; a complete path is accepted only if the whole motion passes the stand-up success test.

Mistracking recovery: a guidepost every library motion is expected to miss here is skipped before
the search; one that skip_after nodes have failed (or the start, which has no alternative) is
skipped for the rest of the search, and the search goes on towards the next one, as paper 1's
search "recovers the mistracking of guideposts".

Late rise (search.late_rise_share > 0): a search whose first pass has not found a motion within
its share of the budget searches again from the start with each node's children ordered
hold-first (by how far their legs move from the node's own keyframe, the zero step first) and
standing reachable at the servos' speed limits, so that it tries the motions an optimiser
finds where the first pass fails: the legs held flexed while the seat carries the pelvis and a
fast rise in the last segment (docs/paper1.md, "Hold flexed, rise late").

The unguided baseline is the same search with no guideposts: children ordered by the distance of
their COM to the standing COM (GP_F), same moves, pruning, success test, limits and budget.
"""

from __future__ import annotations

import itertools
import math
import time
from collections.abc import Callable, Iterable, Iterator, Sequence
from contextlib import AbstractContextManager, contextmanager
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from locomo.learn import Guidepost
from locomo.search.config import DfsConfig
from locomo.search.observers import Observers


class SegmentSimulator(Protocol):
    """What the search needs from the physics (locomo.search.simulator adapts a World)."""

    def root(self) -> tuple[Any, dict[str, float], np.ndarray]: ...
    def segment(self, state: Any, q_from: np.ndarray, q_to: np.ndarray,
                duration_s: float) -> tuple[Any, dict[str, float], bool, np.ndarray]: ...
    def predict_com(self, q: np.ndarray) -> np.ndarray: ...
    def accept(self, keyframes: list[tuple[float, np.ndarray]],
               charge: Callable[[], None]) -> bool: ...
    def release(self, state: Any) -> None: ...


@dataclass(frozen=True)
class LibraryMoves:
    """The training motions as candidate keyframes: at each of `times_ms`, every motion's leg
    angles (`legs`: (n_motions, n_times, 3) hip/knee/ankle pitch, rad) and the COM_x/COM_z it is
    expected to reach then (`com`: (n_motions, n_times, 2), m); `episodes` are the motions'
    indices in the training library, `success` their labels; `keyframe_times_ms` the times of
    the motions' own keyframes after the start (the middle posture, standing), which
    search.library_levels makes search levels."""

    times_ms: tuple[int, ...]
    legs: np.ndarray
    com: np.ndarray
    episodes: tuple[int, ...]
    success: np.ndarray
    keyframe_times_ms: tuple[int, ...] = ()

    def legs_at(self, t_ms: int) -> np.ndarray:
        return self.legs[:, self.times_ms.index(t_ms)]

    def com_at(self, t_ms: int) -> np.ndarray:
        return self.com[:, self.times_ms.index(t_ms)]

    def envelope(self, target_com: np.ndarray) -> dict[int, float]:
        """At each time, the farthest a successful motion's expected COM is from target_com
        (nothing bounds a library without successes)."""
        if not self.success.any():
            return {}
        gone = np.linalg.norm(self.com[self.success] - target_com, axis=-1)
        return {t: float(gone[:, k].max()) for k, t in enumerate(self.times_ms)}

    def top_speed(self) -> np.ndarray:
        """The fastest each leg joint moves in any motion between two of the times (rad/s)."""
        dt_s = np.diff(self.times_ms) / 1000
        return np.max(np.abs(np.diff(self.legs, axis=1)) / dt_s[None, :, None], axis=(0, 1))


@dataclass
class Node:
    t_ms: int
    q: np.ndarray  # keyframe command (full joint vector, rad)
    state: Any
    values: dict[str, float]
    q_measured: np.ndarray  # joint angles the simulation reached (lag behind the command)
    parent: Node | None = None
    subgoal: str | None = None

    def path(self) -> list[Node]:
        node, out = self, []
        while node is not None:
            out.append(node)
            node = node.parent
        return out[::-1]


@dataclass
class SearchResult:
    success: bool
    nodes_expanded: int
    depth: int
    search_s: float
    keyframes: list[tuple[float, np.ndarray]] = field(default_factory=list)
    tracked: list[str] = field(default_factory=list)
    skipped: list[str] = field(default_factory=list)
    budget_exhausted: bool = False
    acceptance_s: float = 0.0  # of search_s: whole-motion replays (robust acceptance)
    cost: dict[str, float] = field(default_factory=dict)  # what it simulated (SearchCost)
    late_pass: bool = False  # the motion came from the late-rise pass (search.late_rise_share)


LIFT_OFF_M = 0.005  # trunk this much above its seated height: the pelvis has left the seat
SUPPORT_MARGIN_M = 0.005
UNSUPPORTED_PENALTY = 1.0  # metres of guidepost distance: tried after every supported candidate
GRID_PENALTY_M = 0.01  # kinematic guesses rank behind library postures of equal predicted gap
DISTINCT_RAD = math.radians(2.0)  # candidates closer than this in every joint are one candidate
DETOUR_M_PER_RAD = 0.05  # 1 cm of expected guidepost miss weighs like 11 deg off the motion
REFINE_PROGRESS = 0.5  # a refinement must at least halve the distance to the box to go on


class BudgetExhausted(Exception):
    pass


class PassSpent(Exception):
    """The first pass has used its share of the nodes (search.late_rise_share)."""


class SubtreeSpent(Exception):
    """The current child of the start has used its share of the nodes (start_children_capped)."""


_start_child_caps: list[tuple[int, list[tuple[int, int]]]] = []  # see start_children_capped
ChildObserver = Callable[["Node", int, "Node | None"], None]
_children: Observers[[Node, int, Node | None]] = Observers()


def observed_children(observer: ChildObserver) -> AbstractContextManager[None]:
    """Within the block, observer(node, t_next, child) after every child the searches of this
    process simulate from `node` towards level t_next (child None: lost or pruned; a diagnosis:
    docs/scripts/map_lost_segments.py)."""
    return _children.observing(observer)


@contextmanager
def start_children_capped(nodes: int) -> Iterator[list[tuple[int, int]]]:
    """Within the block, every search this process starts gives each child of its start at most
    `nodes` nodes for its whole subtree, then abandons it and tries the start's next child (a
    probe, docs/scripts/map_root_share.py; the node budget still holds). Yields the list of
    (child number from 1, nodes spent) of each abandoned child, filled as the searches run. The
    abandoned child's state is released; its subtree's deeper nodes' are not (as after the
    budget's end), which a probe's one search can afford."""
    if nodes < 1:
        raise ValueError(f"start_children_capped: nodes {nodes} must be at least 1")
    abandoned: list[tuple[int, int]] = []
    _start_child_caps.append((nodes, abandoned))
    try:
        yield abandoned
    finally:
        _start_child_caps.remove((nodes, abandoned))


def level_times_ms(settings: DfsConfig, duration_ms: int,
                   keyframe_times_ms: Iterable[int] = ()) -> list[int]:
    """The search's level times after the start (ms): every step_ms up to duration_ms (the
    guidepost times) and, with settings.library_levels, the library motions' own keyframe times
    within (0, duration_ms]. Sampled only every step_ms, a motion followed level by level cuts
    the corner at its middle posture, its deepest lean."""
    levels = set(range(settings.step_ms, duration_ms + 1, settings.step_ms))
    if settings.library_levels:
        levels |= {int(t) for t in keyframe_times_ms if 0 < t <= duration_ms}
    return sorted(levels)


def move_set_top_speed(settings: DfsConfig, hints: LibraryMoves | None) -> np.ndarray:
    """The fastest the search's moves move each leg joint (hip, knee, ankle pitch; rad/s): a
    grid step of `reach` x step_deg per step_ms, or a library move's, whichever is faster."""
    grid_speed = settings.reach * math.radians(settings.step_deg) / (settings.step_ms / 1000)
    top_speed = np.full(3, grid_speed)
    return top_speed if hints is None else np.maximum(top_speed, hints.top_speed())


def reachable_top_speed(settings: DfsConfig, hints: LibraryMoves | None,
                        servo_rad_s: np.ndarray | None) -> np.ndarray:
    """The joint speeds (hip, knee, ankle pitch; rad/s) at which standing must stay reachable
    (settings.reachable_speed): the move set's (move_set_top_speed), or the servos' velocity
    limits `servo_rad_s` (locomo.stages.search.leg_servo_speed_rad_s), which the final segment
    to standing may use although no single move of the search goes that fast."""
    if settings.reachable_speed == "move_set":
        return move_set_top_speed(settings, hints)
    if servo_rad_s is None:
        raise ValueError("search.reachable_speed=servo: the search was given no servo limits")
    return np.asarray(servo_rad_s, dtype=float)


def late_rise_nodes(settings: DfsConfig) -> int:
    """The nodes the late-rise pass is guaranteed (settings.late_rise_share of node_budget,
    rounded down); 0 turns it off. The first pass may use the rest."""
    return int(settings.late_rise_share * settings.node_budget)


def standing_reachable(target_legs: np.ndarray, legs: np.ndarray, top_speed: np.ndarray,
                       left_s: float) -> np.ndarray:
    """Which leg postures (n, 3) still reach the standing legs (3,) in the `left_s` seconds
    left at the joint speeds `top_speed` (reachable_top_speed): the search offers no other."""
    return np.all(np.abs(target_legs - legs) <= top_speed * left_s + 1e-9, axis=-1)


@dataclass
class _Run:
    """Mutable bookkeeping of one search."""

    sim: SegmentSimulator
    settings: DfsConfig
    joints: np.ndarray  # (3, 2) indices: hip, knee, ankle pitch of both legs
    lower: np.ndarray
    upper: np.ndarray
    target_q: np.ndarray
    level_ms: list[int]
    guideposts: dict[int, Guidepost]
    attrs: dict[str, str]
    hints: LibraryMoves | None
    target_com: np.ndarray
    top_speed: np.ndarray  # (3,) rad/s: standing stays reachable at these (reachable_top_speed)
    envelope: dict[int, float]  # t_ms -> farthest a successful motion's COM was from GP_F
    seated_trunk_z_m: float = 0.0
    nodes: int = 0
    skipped: list[str] = field(default_factory=list)
    misses: dict[str, int] = field(default_factory=dict)  # nodes that failed each guidepost
    start_child_cap: tuple[int, list[tuple[int, int]]] | None = None  # start_children_capped
    subtree_end: int | None = None  # nodes at which the current start child's share ends
    pass_end: int | None = None  # nodes at which the first pass ends (late_rise_share)
    hold_first: bool = False  # the late-rise pass: children ordered by how far the legs move

    def charge(self) -> None:
        if self.nodes >= self.settings.node_budget:
            raise BudgetExhausted
        if self.pass_end is not None and self.nodes >= self.pass_end:
            raise PassSpent
        if self.subtree_end is not None and self.nodes >= self.subtree_end:
            raise SubtreeSpent
        self.nodes += 1


def search(sim: SegmentSimulator, settings: DfsConfig, start_q: np.ndarray,
           target_q: np.ndarray, leg_joints: np.ndarray, lower: np.ndarray, upper: np.ndarray,
           duration_ms: int, guideposts: Sequence[Guidepost],
           attribute_columns: dict[str, str], target_com: np.ndarray,
           hints: LibraryMoves | None = None,
           servo_rad_s: np.ndarray | None = None) -> SearchResult:
    """Depth-first search from the start posture to target_q in duration_ms.

    `target_com` is GP_F (COM_x, COM_z): the subgoal of every level when no guidepost is left
    (the unguided baseline). `hints` are candidate keyframes from the training library: the
    motion space the guideposts were learned on (see LibraryMoves). `servo_rad_s` are the leg
    pitch servos' velocity limits (hip, knee, ankle), needed with search.reachable_speed=servo.
    """
    started = time.perf_counter()
    levels = level_times_ms(settings, duration_ms, hints.keyframe_times_ms if hints else ())
    top_speed = reachable_top_speed(settings, hints, servo_rad_s)
    target_com = np.asarray(target_com, dtype=float)
    envelope = hints.envelope(target_com) if hints is not None else {}
    run = _Run(sim, settings, leg_joints, lower, upper, target_q, levels,
               {g.t_ms: g for g in guideposts}, attribute_columns, hints, target_com,
               top_speed, envelope,
               start_child_cap=_start_child_caps[-1] if _start_child_caps else None)
    state, values, q_measured = sim.root()
    run.seated_trunk_z_m = values["trunk_z_m"]
    run.skipped.extend(_out_of_reach(run))
    root = Node(0, start_q.copy(), state, values, q_measured)
    late_nodes = late_rise_nodes(settings)
    if late_nodes:
        if servo_rad_s is None:
            raise ValueError("search.late_rise_share > 0: the search was given no servo limits")
        run.pass_end = settings.node_budget - late_nodes
    found, exhausted, late = None, False, False
    try:
        try:
            found = _expand(run, root)
        except PassSpent:
            found = None
        if found is None and late_nodes:
            # The rest of the budget (at least the share) goes to the late-rise pass. What the
            # first pass learned of the guideposts carries over: the skipped ones stay skipped
            # and its misses count towards skip_after (so where the first pass was cut, i.e. S,
            # shapes the second's skips).
            run.pass_end, run.hold_first = None, True
            run.top_speed = np.asarray(servo_rad_s, dtype=float)
            found = _expand(run, root)
            late = found is not None
    except BudgetExhausted:
        exhausted = True
    elapsed = time.perf_counter() - started
    if found is None:
        return SearchResult(False, run.nodes, 0, elapsed, budget_exhausted=exhausted)
    path = found.path()
    met = _met(run, path)
    return SearchResult(True, run.nodes, len(path) - 1, elapsed,
                        [(n.t_ms / 1000, n.q) for n in path],
                        [g.name for g in guideposts if g.name in met],
                        [g.name for g in guideposts if g.name not in met], late_pass=late)


def _met(run: _Run, path: list[Node]) -> set[str]:
    """The guideposts the found motion passes at their times (a skipped guidepost may still
    be met by the path found after backtracking)."""
    at = {n.t_ms: _attrs(run, n.values) for n in path}
    return {g.name for t, g in run.guideposts.items() if t in at and g.satisfied(at[t])}


def _expand(run: _Run, node: Node) -> Node | None:
    level = run.level_ms.index(node.t_ms) + 1 if node.t_ms else 0
    t_next = run.level_ms[level]
    if t_next == run.level_ms[-1]:
        return _finish(run, node, t_next)
    guidepost = _due(run, t_next)
    found, met = _try_children(run, node, t_next, guidepost)
    if found is not None or guidepost is None or met:
        return found  # children that met the guidepost failed deeper: not a miss of it
    if not _skip_now(run, node, guidepost):
        return None
    return _try_children(run, node, t_next, None)[0]


def _skip_now(run: _Run, node: Node, guidepost: Guidepost) -> bool:
    """Mistracking recovery, after no child of `node` met `guidepost`: backtrack (another
    branch may still meet it) until skip_after nodes have failed it, or skip it at once where
    there is no other branch (the start). The skip holds for the rest of the search: other
    branches reaching this level would pay the same failing tries again."""
    if not run.settings.skip_unmet:
        return False
    run.misses[guidepost.name] = run.misses.get(guidepost.name, 0) + 1
    if node.parent is not None and run.misses[guidepost.name] < run.settings.skip_after:
        return False
    run.skipped.append(guidepost.name)
    return True


def _out_of_reach(run: _Run) -> list[str]:
    """Guideposts every library motion is expected to miss here by more than
    out_of_reach_m (more than refinement closes): skipped before the search tries them, as a
    lower seat puts the early COM_z boxes out of reach."""
    if run.hints is None or not run.settings.skip_unmet:
        return []
    return [g.name for t, g in run.guideposts.items() if t in run.hints.times_ms
            and _gaps(run, g, run.hints.com_at(t)).min() > run.settings.out_of_reach_m]


def _due(run: _Run, t_ms: int) -> Guidepost | None:
    guidepost = run.guideposts.get(t_ms)
    if guidepost is None or guidepost.name in run.skipped:
        return None
    return guidepost


def _try_children(run: _Run, node: Node, t_next: int,
                  guidepost: Guidepost | None) -> tuple[Node | None, int]:
    """The first complete motion through a child of `node`, and how many children met the
    guidepost (were kept and searched on)."""
    subgoal = guidepost or _next_guidepost(run, t_next)
    kept, tries = 0, 0
    capped = node.parent is None and run.start_child_cap is not None
    for q in _candidates(run, node, t_next, subgoal):
        if kept >= run.settings.max_children or tries >= run.settings.tries_per_node:
            break
        tries += 1
        child = found = None
        if capped:
            run.subtree_end = run.nodes + run.start_child_cap[0]
        try:
            child = _simulate_child(run, node, q, t_next, guidepost)
            _children.notify(node, t_next, child)
            if child is None:
                continue
            kept += 1
            child.subgoal = subgoal.name if subgoal else None
            found = _expand(run, child)
        except SubtreeSpent:
            if not capped:
                raise
            run.start_child_cap[1].append((tries, run.nodes))
        except PassSpent:
            # The late-rise pass starts again from the root: the cut path's states are not
            # needed any more (released as the pass unwinds, one per level).
            if child is not None:
                run.sim.release(child.state)
            raise
        finally:
            if capped:
                run.subtree_end = None
        if found is not None:
            return found, kept
        if child is not None:
            run.sim.release(child.state)
    return None, kept


def _next_guidepost(run: _Run, t_ms: int) -> Guidepost | None:
    later = [t for t in run.guideposts if t >= t_ms and run.guideposts[t].name not in run.skipped]
    return run.guideposts[min(later)] if later else None


def _candidates(run: _Run, node: Node, t_next: int, subgoal: Guidepost | None):
    """Keyframe postures one step on, reachable from here, best first: the training library's
    postures at t_next (by the COM each motion is expected to reach), then joint-angle steps
    from here (by the kinematic prediction of their COM, a less trusted guess; last of all
    while the seat still carries the pelvis). In the late-rise pass (run.hold_first) the
    least leg movement from here comes first. A grid step is step_deg per step_ms of this
    level's duration: the same joint speeds whatever the level times (level_times_ms)."""
    step = math.radians(run.settings.step_deg) * (t_next - node.t_ms) / run.settings.step_ms
    reach = run.settings.reach
    offsets = np.array(list(itertools.product(range(-reach, reach + 1), repeat=3))) * step
    grid = np.clip(node.q[run.joints[:, 0]] + offsets, run.lower, run.upper)
    predicted = _predicted(run, node, _full(run, node, grid))
    grid_scores = _gaps(run, subgoal, predicted) + GRID_PENALTY_M + _unsupported(run, predicted)
    library = run.hints is not None and t_next in run.hints.times_ms
    if library and not _lifted(run, node.values["trunk_z_m"]):
        # The planted-feet guess ignores the seat: while it carries the pelvis, extending a
        # joint tips the trunk back or lifts the feet instead of raising the COM.
        grid_scores = grid_scores + UNSUPPORTED_PENALTY
    legs, scores = [grid], [grid_scores]
    if library:
        legs.append(np.clip(run.hints.legs_at(t_next), run.lower, run.upper))
        scores.append(_lookahead(run, t_next) + _detour(run, node))
    legs_next, score = np.concatenate(legs), np.concatenate(scores)
    target = run.target_q[run.joints[:, 0]]
    reachable = standing_reachable(target, legs_next, run.top_speed,
                                   (run.level_ms[-1] - t_next) / 1000)
    legs_next, score = legs_next[reachable], score[reachable]
    score = score + 1e-3 * np.linalg.norm(legs_next - target, axis=1)  # ties: nearer standing
    if run.hold_first:
        # Hold flexed, rise late: the least leg movement first (the zero step holds the
        # keyframe), the usual score among equal moves. Rounded so that float noise in the grid
        # offsets does not split a ring of equal moves.
        moved = np.round(np.linalg.norm(legs_next - node.q[run.joints[:, 0]], axis=1), 6)
        order = np.lexsort((score, moved))
    else:
        order = np.argsort(score, kind="stable")
    full = _full(run, node, legs_next)
    seen: list[np.ndarray] = []
    for i in order:
        if any(np.max(np.abs(legs_next[i] - other)) < DISTINCT_RAD for other in seen):
            continue
        seen.append(legs_next[i])
        yield full[i]


def _full(run: _Run, node: Node, legs: np.ndarray) -> np.ndarray:
    full = np.repeat(node.q[None, :], len(legs), axis=0)
    for k in range(3):
        full[:, run.joints[k]] = legs[:, k:k + 1]
    return full


def _gaps(run: _Run, subgoal: Guidepost | None, com: np.ndarray) -> np.ndarray:
    """Distance of each (COM_x, COM_z) to the subgoal box, or to GP_F when there is none."""
    if subgoal is None:
        return np.linalg.norm(com[:, :2] - run.target_com, axis=1)
    return np.array([subgoal.distance({"COM_x": c[0], "COM_z": c[1]}) for c in com])


def _lookahead(run: _Run, t_next: int) -> np.ndarray:
    """How far each library motion's expected COM passes from every subgoal still ahead: the
    guideposts due from t_next on (not skipped), each at its time, and the final target at the
    end. A keyframe is as good as the rest of the motion it belongs to."""
    total = np.linalg.norm(run.hints.com_at(run.level_ms[-1]) - run.target_com, axis=1)
    for t_ms, guidepost in run.guideposts.items():
        if t_ms >= t_next and guidepost.name not in run.skipped:
            total = total + _gaps(run, guidepost, run.hints.com_at(t_ms))
    return total


def _detour(run: _Run, node: Node) -> np.ndarray:
    """How far each library motion passes from this node's keyframe (metres of guidepost
    distance per radian): the lookahead holds for a motion that is continued, not for a jump
    from one motion's keyframe to another's."""
    if node.t_ms not in run.hints.times_ms:  # the start: every library motion begins there
        return np.zeros(len(run.hints.legs))
    here = node.q[run.joints[:, 0]]
    return DETOUR_M_PER_RAD * np.linalg.norm(run.hints.legs_at(node.t_ms) - here, axis=1)


def _lifted(run: _Run, trunk_z_m: float | np.ndarray) -> bool | np.ndarray:
    """Whether the trunk is above its seated height: the pelvis has left the seat."""
    return trunk_z_m > run.seated_trunk_z_m + LIFT_OFF_M


def _unsupported(run: _Run, predicted: np.ndarray) -> np.ndarray:
    """The planted-feet prediction holds only while the COM stays over the soles once the
    pelvis has left the seat; a candidate predicted to lift off with the COM outside falls."""
    heel, toe = run.sim.predict_com.support_x
    lifted = _lifted(run, predicted[:, 2])
    x = predicted[:, 0]
    outside = (x < heel + SUPPORT_MARGIN_M) | (x > toe - SUPPORT_MARGIN_M)
    return np.where(lifted & outside, UNSUPPORTED_PENALTY, 0.0)


def _predicted(run: _Run, node: Node, full: np.ndarray) -> np.ndarray:
    """Kinematic (COM_x, COM_z, trunk height) of each candidate, offset by the node's
    simulated-vs-kinematic error (chair contact, servo lag, slipping feet)."""
    here = run.sim.predict_com(node.q_measured[None, :])[0]
    measured = np.array([node.values[run.attrs["COM_x"]], node.values[run.attrs["COM_z"]],
                         node.values["trunk_z_m"]])
    return run.sim.predict_com(full) + (measured - here)


def _simulate_child(run: _Run, node: Node, q: np.ndarray, t_next: int,
                    guidepost: Guidepost | None) -> Node | None:
    duration = (t_next - node.t_ms) / 1000
    gap = math.inf
    for attempt in range(run.settings.refine_steps + 1):
        run.charge()
        state, values, fell, q_measured = run.sim.segment(node.state, node.q, q, duration)
        if fell or _stranded(run, t_next, values):
            run.sim.release(state)
            return None
        attrs = _attrs(run, values)
        if guidepost is None or guidepost.satisfied(attrs):
            return Node(t_next, q, state, values, q_measured, node)
        run.sim.release(state)
        # Refining pays only near the box and while it closes the gap: a box out of reach from
        # here (a guidepost this environment cannot meet) must not eat the budget before it is
        # skipped.
        gap, previous = guidepost.distance(attrs), gap
        if attempt == run.settings.refine_steps or gap > REFINE_PROGRESS * previous \
                or gap > run.settings.out_of_reach_m:
            return None
        q = _refine(run, q, attrs, guidepost)
    return None


def _stranded(run: _Run, t_ms: int, values: dict[str, float]) -> bool:
    """Farther from the standing COM than every successful training motion was at this time,
    by more than envelope_margin_m: too far to stand up in the time left (e.g. sat back)."""
    bound = run.envelope.get(t_ms)
    if bound is None:
        return False
    com = np.array([values[run.attrs["COM_x"]], values[run.attrs["COM_z"]]])
    return float(np.linalg.norm(com - run.target_com)) > bound + run.settings.envelope_margin_m


def _attrs(run: _Run, values: dict[str, float]) -> dict[str, float]:
    return {attr: values[column] for attr, column in run.attrs.items()}


def _refine(run: _Run, q: np.ndarray, attrs: dict[str, float], guidepost: Guidepost) -> np.ndarray:
    """One Gauss-Newton step of the leg angles moving the COM to just inside the box."""
    goal = _inside_point(guidepost, attrs)
    error = np.array([goal["COM_x"] - attrs["COM_x"], goal["COM_z"] - attrs["COM_z"]])
    jac = _com_jacobian(run, q)
    delta = np.linalg.lstsq(jac, error, rcond=None)[0]
    legs = np.clip(q[run.joints[:, 0]] + delta, run.lower, run.upper)
    refined = q.copy()
    for k in range(3):
        refined[run.joints[k]] = legs[k]
    return refined


def _inside_point(guidepost: Guidepost, attrs: dict[str, float]) -> dict[str, float]:
    """The point of the box nearest to attrs, moved 20% of the box size (or 2 mm) inside."""
    goal = dict(attrs)
    for attr, (low, high) in guidepost.bounds().items():
        margin = 0.002 if not math.isfinite(high - low) else 0.2 * (high - low)
        goal[attr] = min(max(attrs[attr], low + margin), high - margin)
    return goal


def _com_jacobian(run: _Run, q: np.ndarray, eps: float = 1e-3) -> np.ndarray:
    """d(COM_x, COM_z)/d(hip, knee, ankle) of the kinematic model, by central differences."""
    probes = []
    for k in range(3):
        for sign in (1.0, -1.0):
            probe = q.copy()
            probe[run.joints[k]] += sign * eps
            probes.append(probe)
    com = run.sim.predict_com(np.array(probes))[:, :2]
    return np.stack([(com[2 * k] - com[2 * k + 1]) / (2 * eps) for k in range(3)], axis=1)


def _finish(run: _Run, node: Node, t_end: int) -> Node | None:
    """The last level is the standing target; accept only a motion that passes the test."""
    guidepost = _due(run, t_end)
    run.charge()
    state, values, fell, q_measured = run.sim.segment(node.state, node.q, run.target_q,
                                                      (t_end - node.t_ms) / 1000)
    if fell:
        run.sim.release(state)
        return None
    end = Node(t_end, run.target_q.copy(), state, values, q_measured, node)
    if guidepost is not None and not guidepost.satisfied(_attrs(run, values)) \
            and not _skip_now(run, node, guidepost):
        run.sim.release(state)
        return None
    if run.sim.accept([(n.t_ms / 1000, n.q) for n in end.path()], run.charge):
        return end
    run.sim.release(state)
    return None
