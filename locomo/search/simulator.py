"""The search's view of the physics: segments simulated from saved pybullet states, a kinematic
COM predictor (feet planted flat on the floor), and the stand-up success test for whole paths."""

from __future__ import annotations

import collections
import enum
import math
import time
import weakref
from collections.abc import Callable
from contextlib import AbstractContextManager
from dataclasses import asdict, dataclass, field

import numpy as np

from locomo.episodes import STOP_FROM_FIRST_TICK, play_deferred, retire_world, world_for
from locomo.motions.playback import play
from locomo.motions.standup import StandupSuccessConfig, fall_reason, fallen, slipped
from locomo.parallel import resources
from locomo.robots.kinematics import Kinematics
from locomo.robots.spec import RobotSpec
from locomo.search.acceptance import NominalMargins, RobustAcceptance
from locomo.search.observers import Observers
from locomo.sim.clearance import SoleClearance
from locomo.sim.stability import StabilityValues
from locomo.sim.world import World


class FootPlantedCom:
    """COM_x (forward of the ankle), COM_z (above the sole) and the trunk origin's height above
    the sole, in the gravity frame, for postures whose left sole lies flat on a floor of the
    given slope. `support_x` is the sole's extent along x (heel, toe) relative to the ankle."""

    def __init__(self, robot: RobotSpec, slope_deg: float):
        self.kin = Kinematics(robot)
        foot = robot.foot("l_foot")
        self.foot = self.kin.link_index(foot.link)
        self.trunk = self.kin.link_index(robot.trunk_link)
        self.sole_bottom_z = foot.sole_xyz_m[2] - foot.sole_size_m[2] / 2
        half = foot.sole_size_m[0] / 2
        self.support_x = (foot.sole_xyz_m[0] - half, foot.sole_xyz_m[0] + half)
        self.slope = math.radians(slope_deg)

    def __call__(self, q: np.ndarray) -> np.ndarray:
        frames = self.kin.link_frames(q)
        points = np.stack([self.kin.com_from_frames(frames), frames[..., self.trunk, :3, 3]],
                          axis=-2)
        foot = frames[..., self.foot, :, :]
        rel = np.einsum("...ji,...pj->...pi", foot[..., :3, :3], points - foot[..., None, :3, 3])
        x_f, z_f = rel[..., 0], rel[..., 2] - self.sole_bottom_z
        c, s = math.cos(self.slope), math.sin(self.slope)
        # The sole is pitched toes-up by the slope: rotate foot-frame x/z into the gravity frame.
        x_g, z_g = c * x_f - s * z_f, s * x_f + c * z_f
        return np.stack([x_g[..., 0], z_g[..., 0], z_g[..., 1]], axis=-1)


class SearchState:
    """A state the search reached (a node's, WorldSegments' state): the saved state `state_id`
    of `world` (None once freed), how it was reached, `made_from` (the state and the segment
    q_from -> q_to of duration_s played from it; None: the settled seated root), and the joint
    angles it ends in, `q_end_rad`, so it can be simulated again in another world and checked:
    a search whose world blew up goes on in a fresh one (WorldSegments._leave_world, _here).

    The world is held weakly: a world retired after a blow-up is freed (its pybullet client
    disconnected, episodes.retire_world) once the search has left it, whatever states of it
    the search still holds; `world` is then None."""

    def __init__(self, world: World, state_id: int,
                 made_from: tuple[SearchState, np.ndarray, np.ndarray, float] | None,
                 q_end_rad: np.ndarray):
        self.moved_to(world, state_id)
        self.made_from = made_from
        self.q_end_rad = q_end_rad

    @property
    def world(self) -> World | None:
        return self._world()

    def moved_to(self, world: World, state_id: int) -> None:
        """The state is now `state_id` of `world` (saved there, simulated again: _here)."""
        self._world: weakref.ref[World] = weakref.ref(world)
        self.state_id: int | None = state_id


@dataclass
class _Memo:
    """What one world has simulated for searches with one success test, by what determines it
    (the physics is deterministic from a restored state)."""

    root: tuple[SearchState, dict[str, float], np.ndarray] | None = None
    segments: dict[tuple, tuple[SearchState | None, dict[str, float], bool, np.ndarray]] = \
        field(default_factory=dict)
    accepted: dict[bytes, tuple[int, bool]] = field(default_factory=dict)  # (replays, verdict)
    states: set[SearchState] = field(default_factory=set)  # the saved states held above
    # States searches hold that no entry above remembers (simulated again after a blow-up, or
    # made once the memo was full): a search frees them as it releases them, and the memo
    # frees the rest (a found path's, what a node budget's end left) when it is closed.
    held: set[SearchState] = field(default_factory=set)
    hits: int = 0
    made_by: dict[object, str] = field(default_factory=dict)  # entry key -> search label
    lost_by: dict[tuple, LostBy] = field(default_factory=dict)  # a lost segment's first test
    answered: collections.Counter[tuple[str, str, str]] = \
        field(default_factory=collections.Counter)  # (made by, answered for, kind) -> hits

    def answer(self, key: object, label: str, kind: str) -> None:
        """Count a hit on the entry `key` for the search `label` (kind: segments, verdicts)."""
        self.hits += 1
        self.answered[(self.made_by[key], label, kind)] += 1


MEMO_SEGMENTS = 2500  # saved states remembered (about 190 kB each for HOAP-1 on a chair)


class SearchMemos:
    """The memos one process keeps for its searches, in its pool's resources
    (locomo.parallel.resources), so they live as long as the pool: those of one world at a
    time, per (success test, settle time, standing height, acceptance). A process searches
    one environment at a time, and the saved states a memo holds take memory: starting on
    another world frees the previous one's; closing (the pool's end) frees them all."""

    def __init__(self) -> None:
        self._world: weakref.ref[World] | None = None
        self._memos: dict[str, _Memo] = {}

    @property
    def world(self) -> World | None:
        """The world the memos are of (None: none held, or it was closed and collected)."""
        return self._world() if self._world is not None else None

    @property
    def hits(self) -> int:
        """Segments and verdicts answered from the memos held."""
        return sum(memo.hits for memo in self._memos.values())

    def answered(self) -> collections.Counter[tuple[str, str, str]]:
        """The memos' hits by (the search label that simulated the entry, the search label it
        answered, kind: segments or verdicts), since the memos were last closed."""
        total: collections.Counter[tuple[str, str, str]] = collections.Counter()
        for memo in self._memos.values():
            total.update(memo.answered)
        return total

    def memo(self, world: World, context: str) -> _Memo:
        """The world's memo for this context, the memos of another world freed first."""
        if self.world is not world:
            self.close()
            self._world = weakref.ref(world)
        return self._memos.setdefault(context, _Memo())

    def close(self) -> None:
        """Free every memo's saved states and empty it. A memo is emptied, not only dropped:
        pybullet reuses freed state ids, so a stale memo would answer for other states."""
        memos = self._memos
        self._world, self._memos = None, {}
        for memo in memos.values():
            for state in memo.states | memo.held:
                _discard(state)  # clears state_id: pybullet reuses it for later states
            memo.root = None
            memo.segments.clear()
            memo.accepted.clear()
            memo.states.clear()
            memo.held.clear()
            memo.made_by.clear()
            memo.answered.clear()
            memo.lost_by.clear()


def search_memos() -> SearchMemos:
    """This process's search memos (those of its open pool, see locomo.parallel.resources)."""
    return resources().get("search_memos", SearchMemos)


@dataclass
class SearchCost:
    """What one search run simulated and what the memo answered instead (the stage's
    timing.json `cost`): CPU seconds of the thread running the search (time.thread_time), so
    neither another process's load nor another thread's of this process counts (with one
    worker the searches run in the main process, beside the pipeline's other threads). A
    remembered segment or verdict still costs the search its nodes."""

    segments_simulated: int = 0
    segments_remembered: int = 0
    segment_ticks: int = 0
    segment_cpu_s: float = 0.0
    replays: int = 0  # whole-motion replays simulated (nominal and perturbed)
    verdicts_remembered: int = 0
    replay_cpu_s: float = 0.0
    # Worlds the search left because their physics blew up (a segment's or a nominal
    # replay's), and the states it simulated again in the fresh world (not nodes).
    worlds_left: int = 0
    states_rebuilt: int = 0

    def as_dict(self) -> dict[str, float]:
        return {k: round(v, 3) if isinstance(v, float) else v for k, v in asdict(self).items()}


class LostBy(enum.Enum):
    """The test a lost segment broke first: LossWatch's per-tick tests in their order, else the
    whole segment's (WorldSegments.segment)."""

    FALL = "fall"
    SLIP_TEST = "slip > success test"
    SLIP_MARGIN = "slip > nominal margin"
    BLOW_UP = "blow-up"
    WHOLE_FALL = "whole-segment test: fall"
    WHOLE_SLIP_TEST = "whole-segment test: slip > success test"
    WHOLE_SLIP_MARGIN = "whole-segment test: slip > nominal margin"
    WHOLE_FLIGHT = "whole-segment test: flight"
    WHOLE_BLOW_UP = "whole-segment test: blow-up"


SegmentObserver = Callable[[LostBy | None], None]
_segments: Observers[[LostBy | None]] = Observers()


def observed_segments(observer: SegmentObserver) -> AbstractContextManager[None]:
    """Within the block, observer(lost_by) after every segment a WorldSegments of this process
    answers, simulated or remembered: the test it broke first, None if not lost (a diagnosis:
    docs/scripts/map_lost_segments.py)."""
    return _segments.observing(observer)


class LossWatch:
    """play's stop_early for a segment: true from the first tick that makes the segment lost
    for certain (WorldSegments.segment), by the same tests on that tick alone: a fall, feet
    slipped beyond the success test's limit or the acceptance's nominal one, or a blow-up.
    The search prunes a lost child and never uses where it ended, so simulating the rest of
    its segment would change nothing but the cost. Flights are left to the whole segment's
    test: a sole's height takes kinematics, dearer per tick than what it would save."""

    def __init__(self, world: World, test: StandupSuccessConfig, nominal: NominalMargins,
                 start_xy_m: tuple[float, float]):
        self.world = world
        self.test = test
        self.nominal = nominal
        self.start_xy_m = start_xy_m
        self.slip_limit_m = test.max_foot_slip_mm / 1000  # as slipped() compares
        self.lost = False
        self.broken: LostBy | None = None  # the test that stopped the segment (first true)

    def __call__(self, values: StabilityValues) -> bool:
        slip_m = np.hypot(values.feet_x_m - self.start_xy_m[0],
                          values.feet_y_m - self.start_xy_m[1])
        self.broken = (LostBy.FALL if fallen(values, self.test)
                       else LostBy.SLIP_TEST if slip_m > self.slip_limit_m
                       else LostBy.SLIP_MARGIN if self.nominal.slip_breaks(slip_m)
                       else LostBy.BLOW_UP if self.world.instability is not None else None)
        self.lost = self.broken is not None
        return self.lost


class WorldSegments:
    """SegmentSimulator over one World (see locomo.search.dfs).

    Segments, the start and whole-motion tests are remembered per world: the searches of one
    environment (all guideposts, the ablation subsets, the unguided baseline) share most of
    their trees, and a worker process runs several of them in the same world. A remembered
    result is the one the simulation gives (restoring a state makes it deterministic), so
    results and node counts do not depend on which searches ran before in the process."""

    def __init__(self, world: World, robot: RobotSpec, slope_deg: float,
                 test: StandupSuccessConfig, acceptance: RobustAcceptance, label: str = ""):
        self.world = world
        self.label = label  # the search's, recorded with what it adds to the memo
        self.test = test
        self.acceptance = acceptance
        self.predict_com = FootPlantedCom(robot, slope_deg)
        self.clearance = SoleClearance(robot, slope_deg)
        self.feet_start_xy_m = (0.0, 0.0)  # where the seated robot's feet are (set by root)
        self.cost = SearchCost()
        self.context = repr((test, acceptance.settle_s, acceptance.task.standing_trunk_z_m,
                             acceptance.nominal, acceptance.perturbations))
        self.memo = search_memos().memo(world, self.context)

    def root(self) -> tuple[SearchState, dict[str, float], np.ndarray]:
        if self.memo.root is None:
            values = self.world.reset("seated").as_dict()
            values["trunk_z_m"] = float(self.world.base_pose()[2, 3] - values["feet_z_m"])
            root = SearchState(self.world, self.world.save_state(), None,
                               self.world.joint_positions())
            self.memo.root = (root, values, self.world.joint_positions())
            self.memo.states.add(root)
        state, values, q = self.memo.root
        self.feet_start_xy_m = (values["feet_x_m"], values["feet_y_m"])
        return state, dict(values), q.copy()

    def segment(self, state: SearchState, q_from: np.ndarray, q_to: np.ndarray, duration_s: float
                ) -> tuple[SearchState | None, dict[str, float], bool, np.ndarray]:
        """Play q_from -> q_to from a saved state; `lost` if the robot fell, its feet slipped
        beyond the success test's limit (the whole motion would fail it), the stretch breaks
        the acceptance's nominal margins (no motion through it can be accepted), or the
        simulation blew up (world.instability). A lost segment is pruned, so where it ends is
        never used: it stops at its first lost tick (LossWatch) and saves no state (None). A
        segment that blows up retires its world, and the search goes on in a fresh one
        (_leave_world)."""
        state = self._here(state)
        key = (state, q_from.tobytes(), q_to.tobytes(), duration_s)
        if key in self.memo.segments:
            self.memo.answer(key, self.label, "segments")
            self.cost.segments_remembered += 1
            end_state, end, lost, q = self.memo.segments[key]
            _segments.notify(self.memo.lost_by.get(key))
            return end_state, dict(end), lost, q.copy()
        started = time.thread_time()
        assert state.state_id is not None  # _here made it live
        self.world.restore_state(state.state_id)
        stable_start = self.world.instability is None  # (a root may be unstable as placed)
        watch = LossWatch(self.world, self.test, self.acceptance.nominal, self.feet_start_xy_m)
        # Any tick may lose the segment: stepped in chunks from the first (play's record bit
        # for bit, episodes.play_deferred), a lost one steps at most STOP_CHUNK_TICKS - 1
        # ticks past its end, which nothing reads (the next segment restores a state).
        recording = play_deferred(self.world, [(0.0, q_from), (duration_s, q_to)], duration_s,
                                  watch, STOP_FROM_FIRST_TICK)
        lost_by = watch.broken or self._whole_segment_broken(recording.values, recording.q)
        lost = lost_by is not None
        end = {name: float(column[-1]) for name, column in recording.values.items()}
        made = None if lost else SearchState(self.world, self.world.save_state(),
                                             (state, q_from.copy(), q_to.copy(), duration_s),
                                             recording.q[-1].copy())
        result = (made, end, lost, recording.q[-1])
        if len(self.memo.segments) < MEMO_SEGMENTS:
            self.memo.segments[key] = result
            self.memo.made_by[key] = self.label
            if made is not None:
                self.memo.states.add(made)
            if lost_by is not None:
                self.memo.lost_by[key] = lost_by
        elif made is not None:
            self.memo.held.add(made)
        _segments.notify(lost_by)
        self.cost.segments_simulated += 1
        self.cost.segment_ticks += len(recording.t_s)
        self.cost.segment_cpu_s += time.thread_time() - started
        if stable_start and self.world.instability is not None:
            retire_world(self.world)
            self._leave_world()
        elif self.world.unread_instability() is not None:
            self._leave_world()  # play_deferred retired it: a tick past a lost one blew up
        return made, dict(end), lost, result[3].copy()

    def _whole_segment_broken(self, values: dict[str, np.ndarray], q: np.ndarray
                              ) -> LostBy | None:
        """The whole segment's tests in order, the first broken (None: not lost): a fall, the
        success test's slip, the acceptance's nominal margins (slip, or else flight; the sole
        clearance is computed only when reached: it takes kinematics), a blow-up."""
        if fall_reason(values, self.test) is not None:
            return LostBy.WHOLE_FALL
        if slipped(values, self.test, self.feet_start_xy_m):
            return LostBy.WHOLE_SLIP_TEST
        limit = self.acceptance.nominal.broken_by(values, self.feet_start_xy_m,
                                                  self.clearance(q, values))
        if limit is not None:
            return LostBy.WHOLE_SLIP_MARGIN if limit == "slip" else LostBy.WHOLE_FLIGHT
        return LostBy.WHOLE_BLOW_UP if self.world.instability is not None else None

    def accept(self, keyframes: list[tuple[float, np.ndarray]],
               charge: Callable[[], None]) -> bool:
        """Robust acceptance (locomo.search.acceptance): `charge` pays one node before each
        replay, remembered verdicts included, so node counts do not depend on the memo."""
        key = np.array([np.r_[t, q] for t, q in keyframes]).tobytes()
        if key in self.memo.accepted:
            self.memo.answer(key, self.label, "verdicts")
            self.cost.verdicts_remembered += 1
            replays, verdict = self.memo.accepted[key]
            for _ in range(replays):
                charge()
            return verdict
        replays = 0
        for check in self.acceptance.replays(keyframes):
            charge()
            replays += 1
            self.cost.replays += 1
            spent_cpu_s = self.acceptance.spent_cpu_s  # the replay's own timer (_timed)
            passed = check()
            self.cost.replay_cpu_s += self.acceptance.spent_cpu_s - spent_cpu_s
            if self.world.instability is not None or self.world.unread_instability() is not None:
                # The nominal replay, in the search's world, blew up, or a tick it stepped past
                # its fall did (run_standup retired it either way).
                self._leave_world()
            if not passed:
                self.memo.accepted[key] = (replays, False)
                self.memo.made_by[key] = self.label
                return False
        self.memo.accepted[key] = (replays, True)
        self.memo.made_by[key] = self.label
        return True

    def release(self, state: SearchState | None) -> None:
        """Free a state unless it is remembered (a lost segment saved none)."""
        if state is None or state in self.memo.states:
            return
        self.memo.held.discard(state)
        _discard(state)

    def _leave_world(self) -> None:
        """Go on in this process's world for the same (robot, env, seed) if it is no longer
        this one (retire_world after a blow-up: pybullet keeps something of the non-finite
        state that restoring does not undo): a fresh world, and a memo of its own (the old
        world's states are freed). The states the search still holds are simulated again
        there when next used (_here), from the root, as a fresh world gives them."""
        world = world_for(self.world.robot, self.world.env, self.world.seed)
        if world is self.world:  # not retired: a posture unstable as placed stays so
            return
        self.world = world
        self.memo = search_memos().memo(world, self.context)
        self.cost.worlds_left += 1

    def _here(self, state: SearchState) -> SearchState:
        """The state in this search's world: a state saved in a world the search has left is
        simulated again here (once) from its parent's, as it was reached (not a node), and
        moved here itself (SearchState.moved_to), so the search's nodes and memo keys stay
        the same objects and nothing refers to the world left. A root is the fresh world's."""
        if state.world is self.world:
            return state
        if state.made_from is None:
            root = self.root()[0]
            self._check_same(state, root.q_end_rad, "the seated root")
            return root
        parent, q_from, q_to, duration_s = state.made_from
        start = self._here(parent)
        assert start.state_id is not None  # _here made it live
        self.world.restore_state(start.state_id)
        q_end_rad = play(self.world, [(0.0, q_from), (duration_s, q_to)], duration_s).q[-1]
        self._check_same(state, q_end_rad, f"a {duration_s} s segment")
        _discard(state)  # its world's memo freed it, unless that world has no memo of it
        state.moved_to(self.world, self.world.save_state())
        state.made_from = (start, q_from, q_to, duration_s)  # a root: the fresh one
        self.memo.held.add(state)
        self.cost.states_rebuilt += 1
        return state


    def _check_same(self, state: SearchState, q_end_rad: np.ndarray, what: str) -> None:
        """A state simulated again must end where it was reached, bit for bit: else the fresh
        world would not give what the search saw (the memo's premise), and results would
        depend on where a blow-up happened."""
        if not np.array_equal(q_end_rad, state.q_end_rad):
            raise RuntimeError(
                f"search {self.label!r}: {what} simulated again in a fresh world ends "
                f"{np.abs(q_end_rad - state.q_end_rad).max():.3g} rad from where it was reached")


def _discard(state: SearchState) -> None:
    """Free a state's saved world state, if its world still holds it, and forget its id:
    pybullet reuses a freed id for a later state, which a second discard would free."""
    world = state.world
    if state.state_id is not None and world is not None and world.client_id >= 0:
        world.discard_state(state.state_id)
    state.state_id = None


class KinematicSegments:
    """SegmentSimulator that checks nodes by forward kinematics (search.check = kinematic): a
    node's state is its posture, its stability values those of the posture with the feet planted
    flat (no dynamics, no chair contact), and it is lost once the pelvis has left the seat with
    the COM outside the soles. Whole motions are still accepted by the physics' success test."""

    def __init__(self, physics: WorldSegments, lift_off_m: float):
        self.physics = physics
        self.acceptance = physics.acceptance
        self.predict_com = physics.predict_com
        self.lift_off_m = lift_off_m
        self.seated_trunk_z_m = 0.0

    def root(self) -> tuple[np.ndarray, dict[str, float], np.ndarray]:
        q = self.physics.root()[2]
        values = self._values(q)
        self.seated_trunk_z_m = values["trunk_z_m"]
        return q, values, q.copy()

    def segment(self, state: np.ndarray, q_from: np.ndarray, q_to: np.ndarray,
                duration_s: float) -> tuple[np.ndarray, dict[str, float], bool, np.ndarray]:
        values = self._values(q_to)
        heel, toe = self.predict_com.support_x
        lifted = values["trunk_z_m"] > self.seated_trunk_z_m + self.lift_off_m
        lost = lifted and not heel <= values["com_x_m"] <= toe
        return q_to.copy(), values, lost, q_to.copy()

    def accept(self, keyframes: list[tuple[float, np.ndarray]],
               charge: Callable[[], None]) -> bool:
        return self.physics.accept(keyframes, charge)

    def release(self, state: np.ndarray) -> None:
        pass

    def _values(self, q: np.ndarray) -> dict[str, float]:
        com_x, com_z, trunk_z = self.predict_com(q[None, :])[0]
        return {"com_x_m": float(com_x), "com_z_m": float(com_z), "trunk_z_m": float(trunk_z)}
