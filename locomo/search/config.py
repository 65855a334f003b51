"""Schema of the `search` config group (conf/search/dfs.yaml extends it)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import ClassVar

from locomo.ranges import OneOf, Range, Rule

CHECKS = ("simulate", "kinematic")  # search.check: how nodes are checked
# search.retarget: how library moves are read on another seat (DfsConfig.retarget)
RETARGETS = ("lower_seat_relative", "seated_relative", "absolute")
# search.retarget_slope: how library moves are read on a sloped floor (DfsConfig.retarget_slope)
SLOPE_RETARGETS = ("upright_trunk", "upright_ankles", "trained")
# search.reachable_speed: the joint speeds at which standing must stay reachable (DfsConfig)
REACHABLE_SPEEDS = ("move_set", "servo")


@dataclass
class DfsConfig:
    name: str = "dfs"
    # One search level per guidepost time: a node is a keyframe reached after `step_ms`.
    step_ms: int = 400
    # Where the search has library moves, also a level at each of the training library's own
    # keyframe times (motion.middle_at_ms, the middle posture: the motion's deepest lean), so
    # a library child there is the motion's keyframe itself and a motion followed level by level
    # is replayed exactly instead of cut at its corner (locomo.search.dfs.level_times_ms).
    # Guideposts stay at their own times; a grid step scales with its level's duration.
    library_levels: bool = True
    # Candidate keyframes: each joint changes by k * step_deg, k in -reach..reach.
    step_deg: float = 15.0
    reach: int = 2
    # Also offer the training library's postures at each level time as children (the motion
    # space the guideposts were learned on), besides the joint-angle steps.
    library_moves: bool = True
    # How a library motion is retargeted to the searched seat (locomo.stages.search.played_in):
    # seated_relative = its middle posture as a change of the legs from the seated posture
    # (the training seat's seated angles -> this seat's); absolute = the trained joint angles;
    # lower_seat_relative = seated_relative on seats lower than the training one, else absolute.
    retarget: str = "lower_seat_relative"
    # ... and to the searched floor, where the trained angles tilt the whole body by the slope:
    # upright_trunk = the middle posture's hips turned by the slope, so the trunk keeps its
    # trained orientation to gravity; upright_ankles = its ankles turned (as the standing
    # posture's are), the whole body upright; trained = the trained angles
    # (locomo.standup_library.slope_upright_middles). The default stays trained: upright_trunk
    # cost the +10 deg slope its robust stand-up (7 of 8 held-out worlds, run paper1_rising),
    # upright_ankles slides the feet while seated (docs/paper1.md, "A middle posture upright
    # on the slope").
    retarget_slope: str = "trained"
    # At most this many distinct children that meet the subgoal are kept per node.
    max_children: int = 6
    # Local descent steps that move a missing candidate's COM towards the guidepost box (for
    # misses up to out_of_reach_m, below).
    refine_steps: int = 3
    # Simulated children tried per node before it is given up (or its guidepost skipped).
    tries_per_node: int = 16
    # Simulated segments (expanded nodes) allowed per search; the unguided baseline gets the same.
    node_budget: int = 400
    # simulate: nodes hold pybullet state; kinematic: COM from forward kinematics, feet planted
    # (locomo.search.simulator.KinematicSegments); either way whole motions pass the physics.
    check: str = "simulate"
    # Mistracking recovery: a guidepost that no child can meet is skipped (and recorded)...
    skip_unmet: bool = True
    # ... once this many nodes have failed it (backtracking before that), and before the search
    # when every library motion is expected to miss it here by more than out_of_reach_m (the
    # largest miss refinement tries to close).
    skip_after: int = 3
    out_of_reach_m: float = 0.005
    # A node farther from the standing COM than every successful training motion was at that
    # time, by more than this, is pruned: it cannot stand up in the time left.
    envelope_margin_m: float = 0.03
    # A candidate keyframe is offered only if the standing legs are still reachable from it in
    # the time left (locomo.search.dfs.reachable_top_speed) at these joint speeds: move_set =
    # the fastest the search's own moves go (grid and library); servo = the robot's servo
    # velocity limit per leg joint (max_velocity_rad_s), which admits postures held flexed
    # until late and a fast final rise (docs/paper1.md, "Is the miss the search or the
    # physics?"). Added after search schema 12 at move_set (locomo.reads.ADDED_AT_DEFAULT).
    reachable_speed: str = "move_set"
    # Late rise: this share of node_budget is kept for a second pass from the start, run when
    # the first has found no motion within the rest: each node's children ordered by how far
    # the legs move from its keyframe (holding it first), standing reachable at the servos'
    # velocity limits, so the legs may stay flexed while the seat carries the pelvis and rise
    # fast in the last segment (locomo.search.dfs, docs/paper1.md "Hold flexed, rise late").
    # Nodes count as in the first pass. 0 = off; 1 = the late-rise pass alone. Added after
    # search schema 12 at 0 (locomo.reads.ADDED_AT_DEFAULT).
    late_rise_share: float = 0.0
    # Optimiser fallback: where every guided search (the fallback order) finds no motion, a
    # cross-entropy optimiser over the same level keyframes (leg pitch angles, continuous, not
    # the grid's 15 deg lattice) looks for one judged by the same robust acceptance, with this
    # many whole-motion replays, each a node (locomo.search.optimiser; docs/paper1.md "Why the
    # search misses the probe's motion"). Its motion is then the environment's (search run
    # `optimiser`). 0 = off. Added after search schema 12 at 0 (locomo.reads.ADDED_AT_DEFAULT).
    optimiser_replays: int = 0
    # Guidepost subsets searched per environment for the ablation table ("all" = every one).
    ablation: list[str] = field(
        default_factory=lambda: [
            "all", "GP_1", "GP_2", "GP_3", "GP_4", "GP_5", "GP_1+GP_3+GP_4", "GP_1+GP_2",
        ]
    )
    # The library-unguided baseline: no guideposts, but the library's moves and envelope.
    run_unguided: bool = True
    # The blind baseline (paper 1's exploding search space): no library moves, no guideposts,
    # no training envelope; grid children ordered by their planted-feet kinematic distance to
    # this environment's standing COM. Its budget is max(node_budget, blind_budget_factor x the
    # guided search's nodes) where guided succeeded, so a blind search failing within it shows
    # guided is that much cheaper; node_budget where guided failed.
    run_blind: bool = True
    blind_budget_factor: float = 10.0
    # Robust acceptance: a whole motion must also pass the success test in every world of the
    # perturbation suite's acceptance set (each replay costs a node), and nominally keep its
    # feet within accept_max_foot_slip_mm and never have both feet off the floor for more than
    # accept_both_feet_off_ticks ticks (stricter than the shared success test, which the
    # training labels keep).
    robust_acceptance: bool = True
    accept_max_foot_slip_mm: float = 15.0
    accept_both_feet_off_ticks: int = 0

    RANGES: ClassVar[dict[str, Rule]] = {
        "step_ms": Range(0, None, low_open=True, unit="ms"),
        "step_deg": Range(0, None, low_open=True, unit="deg"),
        "reach": Range(1, None),
        "max_children": Range(1, None),
        "refine_steps": Range(0, None),
        "tries_per_node": Range(1, None),
        "node_budget": Range(1, None),
        "check": OneOf(CHECKS),
        "retarget": OneOf(RETARGETS),
        "retarget_slope": OneOf(SLOPE_RETARGETS),
        "skip_after": Range(1, None),
        "out_of_reach_m": Range(0, None, unit="m"),
        "envelope_margin_m": Range(0, None, unit="m"),
        "reachable_speed": OneOf(REACHABLE_SPEEDS),
        "late_rise_share": Range(0, 1),
        "optimiser_replays": Range(0, None),
        "blind_budget_factor": Range(1, None),
        "accept_max_foot_slip_mm": Range(0, None, unit="mm"),
        "accept_both_feet_off_ticks": Range(0, None),
    }
