"""The stand-up training library played in one environment: its keyframes, episodes and the
posture every motion ends in.

Shared by the stages that play the library (generate executes it in the training environment;
search retargets it to the searched one), so that neither imports the other.
"""

from __future__ import annotations

import numpy as np

from locomo.episodes import (
    StandupTask,
    freeze,
    seated_posture,
    standing_posture,
    standing_trunk_z,
)
from locomo.motions.standup import (
    StandupLibraryConfig,
    leg_pitch_indices,
    middle_postures_deg,
    training_keyframes,
    with_held,
    with_legs,
)
from locomo.robots.spec import RobotSpec
from locomo.sim.config import EnvConfig


def final_posture(robot: RobotSpec, env: EnvConfig, library: StandupLibraryConfig) -> np.ndarray:
    """The posture every motion of the library ends in, as commanded: standing upright on this
    floor with the library's held joints (the arms reaching forward)."""
    return with_held(standing_posture(robot, env), robot.joint_names, library.hold_deg)


def library_keyframes(robot: RobotSpec, env: EnvConfig, library: StandupLibraryConfig,
                      seed: int, relative_to: EnvConfig | None = None,
                      slope_rule: str = "trained",
                      ) -> tuple[np.ndarray, list[list[tuple[float, np.ndarray]]]]:
    """The middle postures (deg) and each training motion's keyframes in this environment:
    from its seated posture through the middle posture to its standing posture.

    With `relative_to` (the environment the library was trained in) each middle posture is
    taken as a change of the legs from the seated posture (see seated_relative_middles), not
    as absolute angles; a `slope_rule` other than trained turns a leg joint by this floor's
    slope (see slope_upright_middles). The middle postures returned are then this environment's."""
    names = robot.joint_names
    seated_q = with_held(seated_posture(robot, env, seed), names, library.hold_deg)
    standing_q = final_posture(robot, env, library)
    middles = middle_postures_deg(library)
    if relative_to is not None:
        trained_q = seated_posture(robot, relative_to, seed)
        middles = seated_relative_middles(robot, middles, seated_q, trained_q)
    if slope_rule != "trained":
        middles = slope_upright_middles(robot, middles, env.slope_deg, slope_rule)
    return middles, [training_keyframes(seated_q, with_legs(seated_q, robot, legs), standing_q,
                                        library) for legs in middles]


def library_keyframe_times_ms(library: StandupLibraryConfig) -> tuple[int, ...]:
    """The times (ms) of every library motion's own keyframes after the start (the middle
    posture at motion.middle_at_ms, standing at motion.duration_ms), as training_keyframes
    places them: search.library_levels makes them search levels."""
    empty = np.zeros(0)
    return tuple(round(t_s * 1000) for t_s, _ in training_keyframes(empty, empty, empty, library)
                 if t_s > 0)


def seated_relative_middles(robot: RobotSpec, middles_deg: np.ndarray, seated_q: np.ndarray,
                            trained_seated_q: np.ndarray) -> np.ndarray:
    """(n, 3) middle postures (deg) retargeted as the change of the legs from the seated posture:
    this seat's seated hip, knee and ankle pitch plus each middle posture's offset from the
    training seat's, within the joint limits. A motion that leans with the knees as they sat in
    training keeps them as they sit here: on a lower seat the knees sit more flexed, and an
    absolute middle posture would extend them while the seat still carries the pelvis, pushing
    the feet forward (docs/paper1.md, "Library moves relative to the seated posture")."""
    legs = leg_pitch_indices(robot)[:, 0]
    offset_deg = np.degrees(seated_q[legs] - trained_seated_q[legs])
    limits = [robot.joint(robot.joint_names[j]) for j in legs]
    lower = np.array([j.lower_deg for j in limits])
    upper = np.array([j.upper_deg for j in limits])
    return np.clip(middles_deg + offset_deg, lower, upper)


# The leg joint (index in hip, knee, ankle pitch) each search.retarget_slope rule turns by the
# slope: the ankles turn the whole body above them, the hips only the trunk.
SLOPE_TURNED_JOINT = {"upright_ankles": 2, "upright_trunk": 0}


def slope_upright_middles(robot: RobotSpec, middles_deg: np.ndarray, slope_deg: float,
                          rule: str) -> np.ndarray:
    """(n, 3) middle postures (deg) with one leg joint turned against the floor's slope, within
    the joint limits (search.retarget_slope). On a slope the trained angles tilt the whole body
    by the slope (back, on a rising floor). upright_ankles turns the ankles, as the standing
    posture's are (episodes.standing_posture), so shanks, thighs and trunk keep their training
    orientation to gravity; upright_trunk turns the hips, the one leg joint free while the seat
    carries the pelvis and the feet are planted, so the trunk keeps it (docs/paper1.md, "A
    middle posture upright on the slope")."""
    joint_index = SLOPE_TURNED_JOINT[rule]
    leg = leg_pitch_indices(robot)[joint_index, 0]
    joint = robot.joint(robot.joint_names[leg])
    out = middles_deg.copy()
    out[:, joint_index] = np.clip(out[:, joint_index] - slope_deg, joint.lower_deg,
                                  joint.upper_deg)
    return out


def library_tasks(robot: RobotSpec, env: EnvConfig, library: StandupLibraryConfig,
                  seed: int) -> tuple[np.ndarray, list[StandupTask]]:
    """The middle postures (deg) and one task per training motion."""
    middles, motions = library_keyframes(robot, env, library, seed)
    trunk_z = standing_trunk_z(robot, env, seed)
    duration_s = (library.duration_ms + library.settle_ms) / 1000
    # A fall from the end of the commanded motion on decides the label (slices and searches
    # read nothing later); early stop ends the episode there.
    return middles, [StandupTask(robot, env, seed, freeze(keyframes), duration_s,
                                 library.success, trunk_z, library.duration_ms / 1000,
                                 library.early_stop) for keyframes in motions]
