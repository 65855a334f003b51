"""CPG omnidirectional walk (paper 2, Eq. 1-4; tuned on the DARwIn-OP, any robot with the walk's
joint roles can use it: `WalkerBody.from_spec`).

Rhythm: coupled phase oscillators (Eq. 1)
    dtheta_i/dt = omega_i + sum_j K_ij sin(theta_j - theta_i - phi_ij)
integrated with one classical Runge-Kutta (RK4) step per control tick (deterministic, explicit).
Outputs: Eq. 2, q_i = A_i sin(theta_i) + q_i0, applied - as in the Robotis walking engine - to
the foot trajectories in the body frame, which leg inverse kinematics turns into joint angles:

  oscillator  omega  drives (each term is A sin(theta) + q0)
  l_leg/r_leg  w     foot x = X sin, foot y = Y/2 sin +- |Y|/2, foot yaw = A/2 sin +- |A|/2
  sway         w     lateral body sway: both feet y += swing_rl sin (body over the stance foot)
  l_lift/r_lift w    foot lift = foot_height * smoothstep(max(0, (sin - c) / (1 - c))),
                     c = sin(pi dsp / 2): Eq. 2 rectified at the floor (down for the DSP fraction)
  l_arm/r_arm  w     shoulder pitch += arm_gain * X sin (arms swing against the legs)
  bob          2w    vertical body bob: both feet z += swing_td sin + swing_td (Robotis z_swap)

The seven 1:1 oscillators are coupled all-to-all with gain K and biases phi_ij = psi_j - psi_i
(psi = configured phase offsets), so any perturbation decays back to the gait pattern. The bob
runs at twice the gait frequency; Eq. 1's sine coupling only locks 1:1, so it is uncoupled
(K = 0) and starts in phase with the pattern.

Commands (Eq. 3): x_amp (forward), y_amp (left), a_amp (turn left) are normalised to [-1, 1]
of x_max_mm, y_max_mm and a_max_deg. The amplitudes follow Eq. 4 once per half gait cycle (each
step), with the command as the cap; between updates the amplitude ramps linearly so the joint
targets stay continuous. A gait envelope (0..1) scales every oscillating term: it ramps up
from the standing pose when walking starts and back down after stop(). See docs/motions.md.

Feedback on top (each 0 = off in CpgWalkParams, set in robot_walk/<robot>.yaml): the gyro balance
terms;
a servo lead (leg targets + lead * their rate, against the servo model's first-order lag); the
Eq. 5 slow-down (`zmp_feedback`: the ZMP outside the support polygon lowers `speed_scale`,
which caps the command at each Eq. 4 update); a heading hold (the integrated yaw rate turns
the walk back while no turn is commanded). `perturb_phases` kicks the oscillators, and
`phase_error_rad` / `coupling_rate_rad_s` show Eq. 1 pulling them back.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Mapping
from dataclasses import MISSING, dataclass, field, fields
from typing import Any, ClassVar

import numpy as np
from numpy.typing import NDArray

from locomo.motions.leg_ik import leg_ik, rot_z
from locomo.ranges import Range, Rule, check
from locomo.robots.legs import LegGeometry
from locomo.robots.roles import LEG_ROLES, SIDES, Side, side_role
from locomo.robots.spec import RobotSpec

LOCKED_OSCILLATORS = ("l_leg", "r_leg", "sway", "l_lift", "r_lift", "l_arm", "r_arm")
OSCILLATORS = (*LOCKED_OSCILLATORS, "bob")
AXES = ("x", "y", "a")
# The ZMP excess the slow-down counts at most (m): no support at all (margin -inf) is this.
ZMP_EXCESS_CAP_M = 0.1
WALKER = "the CPG walk"  # who needs the walk's joint roles, in MissingRole's line
# The leg joints the gyro balance moves, as indices into a leg's LEG_ROLES order.
HIP_ROLL, KNEE, ANKLE_PITCH, ANKLE_ROLL = (LEG_ROLES.index(role) for role in (
    "hip_roll", "knee", "ankle_pitch", "ankle_roll"))


# ----------------------------------------------------------------------------- Eq. 1, 2, 4


class PhaseOscillators:
    """Eq. 1: N phase oscillators, integrated by RK4 (phases kept unwrapped, in rad)."""

    def __init__(
        self,
        omega_rad_s: NDArray[np.float64],
        coupling_per_s: NDArray[np.float64],
        bias_rad: NDArray[np.float64],
        phases_rad: NDArray[np.float64],
    ) -> None:
        self.omega = np.asarray(omega_rad_s, dtype=float)
        self.coupling = np.asarray(coupling_per_s, dtype=float)
        self.bias = np.asarray(bias_rad, dtype=float)
        self.phases = np.asarray(phases_rad, dtype=float).copy()
        n = len(self.omega)
        if self.coupling.shape != (n, n) or self.bias.shape != (n, n) or self.phases.shape != (n,):
            raise ValueError(
                f"PhaseOscillators: need omega (n,), K and phi (n, n), phases (n,); n={n}"
            )

    def derivative(self, phases: NDArray[np.float64]) -> NDArray[np.float64]:
        """dtheta_i/dt = omega_i + sum_j K_ij sin(theta_j - theta_i - phi_ij)."""
        differences = phases[None, :] - phases[:, None] - self.bias
        return self.omega + np.sum(self.coupling * np.sin(differences), axis=1)

    def step(self, dt_s: float) -> None:
        """Advance by one classical RK4 step of dt_s."""
        k1 = self.derivative(self.phases)
        k2 = self.derivative(self.phases + 0.5 * dt_s * k1)
        k3 = self.derivative(self.phases + 0.5 * dt_s * k2)
        k4 = self.derivative(self.phases + dt_s * k3)
        self.phases = self.phases + dt_s / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


def oscillator_output(amplitude: float, phase_rad: float, neutral: float = 0.0) -> float:
    """Eq. 2: q = A sin(theta) + q0."""
    return amplitude * math.sin(phase_rad) + neutral


def eq4_update(amplitude: float, command: float, alpha: float = 0.25, beta: float = 0.5) -> float:
    """Eq. 4 on normalised amplitudes (x_max = 1), with the command as target and cap.

    command 0 -> no drive: decay u(1 - beta); command >= u -> accelerate min(u + alpha, command);
    command < u -> decelerate max(u - alpha, command). With command +-1 the caps are Eq. 4's
    +-x_max exactly.
    """
    if command == 0.0:
        return amplitude * (1.0 - beta)
    if command >= amplitude:
        return min(amplitude + alpha, command)
    return max(amplitude - alpha, command)


def rectified_lift(phase_rad: float, height_m: float, dsp_ratio: float) -> float:
    """Foot lift from Eq. 2: sin(theta) clipped at the floor, then smoothed.

    The foot is down while sin(theta) <= c = sin(pi dsp / 2), i.e. for the double-support
    fraction of the cycle; r = (sin - c) / (1 - c) in [0, 1] goes through smoothstep
    r^2 (3 - 2 r) so the foot leaves and meets the floor with zero vertical speed (as the
    Robotis engine's raised-cosine lift does).
    """
    threshold = math.sin(math.pi * dsp_ratio / 2.0)
    rise = max(0.0, (math.sin(phase_rad) - threshold) / (1.0 - threshold))
    return height_m * rise * rise * (3.0 - 2.0 * rise)


# ----------------------------------------------------------------------------- parameters

_DEFAULT_PHASE_OFFSETS_DEG = {
    "l_leg": 0.0, "r_leg": 180.0, "sway": 90.0, "l_lift": 90.0, "r_lift": 270.0,
    "l_arm": 0.0, "r_arm": 180.0,
}  # fmt: skip


_POSITIVE_S = Range(0, None, low_open=True, unit="s")
_NOT_NEGATIVE = Range(0, None)


@dataclass(frozen=True, kw_only=True)
class CpgWalkParams:
    """Walker parameters in SI units; `from_config` reads the mm/deg keys of a robot's
    walking defaults (conf/motion/robot_walk/<robot>.yaml).

    The gait's timing and geometry (tick to a_max_rad) are the robot's and have no default; the
    oscillator pattern's defaults are the walker's, and every feedback term defaults to off."""

    tick_s: float
    period_s: float
    dsp_ratio: float
    foot_height_m: float
    swing_rl_m: float
    swing_td_m: float
    x_offset_m: float
    y_offset_m: float
    z_offset_m: float
    hip_pitch_offset_rad: float
    arm_swing_gain_rad_per_m: float
    x_max_m: float
    y_max_m: float
    a_max_rad: float
    alpha: float = 0.25
    beta: float = 0.5
    coupling_per_s: float = 2.0
    start_ramp_s: float = 0.6
    stop_amplitude: float = 0.02
    initial_phase_rad: float = -math.pi / 2.0
    phase_offsets_rad: Mapping[str, float] = field(
        default_factory=lambda: {k: math.radians(v) for k, v in _DEFAULT_PHASE_OFFSETS_DEG.items()}
    )
    bob_phase_offset_rad: float = -math.pi / 2.0
    pose_rad: Mapping[str, float] = field(default_factory=dict)
    # Gyro balance feedback (Robotis walking engine style): joint offset = gain * body rate,
    # on both legs; gains in rad per rad/s (s). Roll rate -> hip and ankle roll, pitch rate ->
    # knee and ankle pitch. 0 = open loop.
    balance_hip_roll_s: float = 0.0
    balance_ankle_roll_s: float = 0.0
    balance_knee_s: float = 0.0
    balance_ankle_pitch_s: float = 0.0
    # Servo lag compensation: the servo model drives the joint speed to kp * error, a first-order
    # lag of 1/kp (67 ms for the MX-28 model's kp 15/s, a 35 deg phase lag at the gait
    # frequency); adding lead * dq/dt of the CPG's own trajectory makes the joints follow it.
    servo_lead_s: float = 0.0
    # Eq. 5 slow-down (zmp_action "slow" of a walk run): the ZMP's excess beyond
    # zmp_tolerance_m outside the support polygon (capped at ZMP_EXCESS_CAP_M), low-passed
    # over zmp_filter_s (Eq. 5's second difference of the COM spikes at foot impacts), lowers
    # the speed scale by zmp_slow_per_m per m of it, down to zmp_min_speed_scale. The scale
    # multiplies the Eq. 3 command at each Eq. 4 update (each step).
    zmp_tolerance_m: float = 0.0
    zmp_filter_s: float = 0.3
    zmp_slow_per_m: float = 0.0
    zmp_min_speed_scale: float = 1.0
    # Heading hold: while the turn command is 0, the trunk's yaw since the command (gyro z,
    # integrated) gives a turn amplitude of -heading_hold_per_rad * yaw, at most
    # heading_hold_max_amp, at each Eq. 4 update. 0 = open loop (the walk drifts in yaw).
    heading_hold_per_rad: float = 0.0
    heading_hold_max_amp: float = 0.0

    # The one range of each parameter, for a CpgWalkParams built in code and for the robot's
    # walking defaults (from_config builds one); keys by field name (SI units).
    RANGES: ClassVar[dict[str, Rule]] = {
        "tick_s": _POSITIVE_S,
        "period_s": _POSITIVE_S,
        "dsp_ratio": Range(0, 1, high_open=True),
        "x_max_m": Range(0, None, low_open=True, unit="m"),
        "y_max_m": Range(0, None, low_open=True, unit="m"),
        "a_max_rad": Range(0, None, low_open=True, unit="rad"),
        "alpha": Range(0, 1, low_open=True),
        "beta": Range(0, 1),
        "coupling_per_s": _NOT_NEGATIVE,
        "start_ramp_s": _POSITIVE_S,
        "stop_amplitude": _NOT_NEGATIVE,
        "servo_lead_s": Range(0, None, unit="s"),
        "zmp_tolerance_m": Range(0, None, unit="m"),
        "zmp_filter_s": _POSITIVE_S,
        "zmp_slow_per_m": _NOT_NEGATIVE,
        "zmp_min_speed_scale": Range(0, 1, low_open=True),
        "heading_hold_per_rad": _NOT_NEGATIVE,
        "heading_hold_max_amp": Range(0, 1),
    }

    def __post_init__(self) -> None:
        _check_params(self)

    @classmethod
    def from_config(cls, cfg: Mapping[str, Any]) -> CpgWalkParams:
        """Read robot_walk/<robot>.yaml keys (mm, deg, ms); unknown keys are an error."""
        unknown = sorted(set(cfg) - set(_CONFIG_KEYS))
        if unknown:
            raise ValueError(
                f"cpg_walk: unknown key '{unknown[0]}' (allowed: {sorted(_CONFIG_KEYS)})"
            )
        missing = [key for key in ROBOT_KEYS if key not in cfg]
        if missing:
            raise ValueError(f"cpg_walk: missing key '{missing[0]}' (the robot's walking "
                             "defaults give the gait's timing and geometry)")
        values: dict[str, Any] = {}
        for key, raw in cfg.items():
            name, convert = _CONFIG_KEYS[key]
            try:
                values[name] = convert(raw)
            except (TypeError, ValueError, AttributeError):
                raise ValueError(f"cpg_walk: {key}: bad value {raw!r}") from None
        return cls(**values)


def _from_milli(raw: Any) -> float:
    """A config's mm or ms value in m or s."""
    return float(raw) / 1000.0


def _from_deg(raw: Any) -> float:
    return math.radians(float(raw))


def _deg_map(raw: Mapping[str, Any]) -> dict[str, float]:
    return {str(k): _from_deg(v) for k, v in dict(raw).items()}


_CONFIG_KEYS: dict[str, tuple[str, Any]] = {
    "tick_ms": ("tick_s", _from_milli),
    "period_ms": ("period_s", _from_milli),
    "dsp_ratio": ("dsp_ratio", float),
    "foot_height_mm": ("foot_height_m", _from_milli),
    "swing_rl_mm": ("swing_rl_m", _from_milli),
    "swing_td_mm": ("swing_td_m", _from_milli),
    "x_offset_mm": ("x_offset_m", _from_milli),
    "y_offset_mm": ("y_offset_m", _from_milli),
    "z_offset_mm": ("z_offset_m", _from_milli),
    "hip_pitch_offset_deg": ("hip_pitch_offset_rad", _from_deg),
    "arm_swing_gain_deg_per_mm": ("arm_swing_gain_rad_per_m", lambda v: _from_deg(v) * 1000.0),
    "x_max_mm": ("x_max_m", _from_milli),
    "y_max_mm": ("y_max_m", _from_milli),
    "a_max_deg": ("a_max_rad", _from_deg),
    "alpha": ("alpha", float),
    "beta": ("beta", float),
    "coupling_per_s": ("coupling_per_s", float),
    "start_ramp_s": ("start_ramp_s", float),
    "stop_amplitude": ("stop_amplitude", float),
    "initial_phase_deg": ("initial_phase_rad", _from_deg),
    "phase_offsets_deg": ("phase_offsets_rad", _deg_map),
    "bob_phase_offset_deg": ("bob_phase_offset_rad", _from_deg),
    "pose_deg": ("pose_rad", _deg_map),
    "balance_hip_roll_s": ("balance_hip_roll_s", float),
    "balance_ankle_roll_s": ("balance_ankle_roll_s", float),
    "balance_knee_s": ("balance_knee_s", float),
    "balance_ankle_pitch_s": ("balance_ankle_pitch_s", float),
    "servo_lead_ms": ("servo_lead_s", _from_milli),
    "zmp_tolerance_mm": ("zmp_tolerance_m", _from_milli),
    "zmp_filter_ms": ("zmp_filter_s", _from_milli),
    "zmp_slow_per_mm": ("zmp_slow_per_m", lambda v: float(v) * 1000.0),
    "zmp_min_speed_scale": ("zmp_min_speed_scale", float),
    "heading_hold_per_rad": ("heading_hold_per_rad", float),
    "heading_hold_max_amp": ("heading_hold_max_amp", float),
}  # fmt: skip


# The config keys of the robot's gait: CpgWalkParams' fields without a default.
ROBOT_KEYS = tuple(key for key, (name, _) in _CONFIG_KEYS.items()
                   if name in {f.name for f in fields(CpgWalkParams)
                               if f.default is MISSING and f.default_factory is MISSING})


def _check_params(p: CpgWalkParams) -> None:
    for f in fields(p):
        value = getattr(p, f.name)
        if isinstance(value, float) and not math.isfinite(value):
            raise ValueError(f"cpg_walk: {f.name}: {value!r} is not finite")
    check(p, CpgWalkParams, "cpg_walk.")
    if set(p.phase_offsets_rad) != set(LOCKED_OSCILLATORS):
        raise ValueError(f"cpg_walk: phase_offsets_deg: need exactly the keys {LOCKED_OSCILLATORS}")


@dataclass(frozen=True)
class WalkerBody:
    """What the walker needs of a robot, resolved from its spec once (`from_spec`): its joints
    (spec order), the joints of the walk's roles (each side's leg, LEG_ROLES order, and
    shoulder pitch) and its leg geometry; the walker's ticks only look them up."""

    robot: str
    joint_names: tuple[str, ...]
    legs: Mapping[Side, tuple[str, ...]]
    shoulder_pitch: Mapping[Side, str]
    leg: LegGeometry

    @classmethod
    def from_spec(cls, spec: RobotSpec) -> WalkerBody:
        """MissingRole (one line naming the robot and the role) if a walk role is undeclared."""
        legs = {side: tuple(spec.role(side_role(side, role), WALKER) for role in LEG_ROLES)
                for side in SIDES}
        shoulders = {side: spec.role(side_role(side, "shoulder_pitch"), WALKER)
                     for side in SIDES}
        return cls(spec.name, tuple(spec.joint_names), legs, shoulders,
                   LegGeometry.from_spec(spec, WALKER))

    @functools.cached_property
    def leg_joints(self) -> frozenset[str]:
        """Both legs' joints: the servo lead applies to them (the legs carry the body, the arms'
        lag is harmless)."""
        return frozenset(name for side in SIDES for name in self.legs[side])

    def check_params(self, params: CpgWalkParams) -> None:
        """Raise ValueError naming the key if `params` cannot drive this body: pose_deg must
        name joints of the robot that are not leg joints (legs come from IK)."""
        bad = sorted(set(params.pose_rad) - (set(self.joint_names) - self.leg_joints))
        if bad:
            raise ValueError(f"cpg_walk: pose_deg: '{bad[0]}' is a leg joint or not a joint of "
                             f"robot {self.robot} (legs come from IK)")


def check_walk(params: CpgWalkParams, spec: RobotSpec) -> None:
    """What CpgWalker(params, WalkerBody.from_spec(spec)) checks, without building a walker:
    the walk's joint roles and leg shape (MissingRole, LegShapeError) and the pose
    (ValueError), each one line naming the robot or the key."""
    WalkerBody.from_spec(spec).check_params(params)


# ----------------------------------------------------------------------------- the walker


def _network(params: CpgWalkParams) -> PhaseOscillators:
    omega = 2.0 * math.pi / params.period_s
    n = len(OSCILLATORS)
    psi = np.array([params.phase_offsets_rad[name] for name in LOCKED_OSCILLATORS] + [0.0])
    coupling = np.zeros((n, n))
    locked = len(LOCKED_OSCILLATORS)
    coupling[:locked, :locked] = params.coupling_per_s
    np.fill_diagonal(coupling, 0.0)
    bias = psi[None, :] - psi[:, None]  # phi_ij = psi_j - psi_i
    phases = params.initial_phase_rad + psi
    phases[-1] = 2.0 * params.initial_phase_rad + params.bob_phase_offset_rad
    omegas = np.full(n, omega)
    omegas[-1] = 2.0 * omega
    return PhaseOscillators(omegas, coupling, bias, phases)


class CpgWalker:
    """Omnidirectional CPG walk: command(x, y, a) in [-1, 1], step(dt) -> joint targets (rad).

    Starts walking in place (the gait envelope ramps from the standing pose over start_ramp_s).
    stop() drives the command to zero and, once the amplitudes have decayed below
    stop_amplitude, ramps the envelope back to the standing pose.
    """

    def __init__(self, params: CpgWalkParams, body: WalkerBody) -> None:
        body.check_params(params)
        self.params = params
        self.body = body
        self.leg = body.leg
        self.oscillators = _network(params)
        self.time_s = 0.0
        self._command = np.zeros(3)
        self._amp_from = np.zeros(3)  # Eq. 4 value at the last half-cycle boundary
        self._amp_to = np.zeros(3)  # Eq. 4 value the amplitude reaches at the next boundary
        self._half_cycle = self._half_cycle_index()
        self.envelope = 0.0
        self._stopping = False
        self.foot_poses: dict[str, tuple[float, float, float, float]] = {}
        self._previous_targets: dict[str, float] | None = None  # for the servo lead
        self.speed_scale = 1.0  # Eq. 5 slow-down (zmp_feedback), multiplies the command
        self.zmp_excess_m = 0.0  # low-passed ZMP excess outside the support (zmp_feedback)
        self.heading_rad = 0.0  # trunk yaw since the last command (gyro z, heading hold)

    # --- commands
    def command(self, x_amp: float, y_amp: float, a_amp: float) -> None:
        """Targets for the normalised amplitudes, each in [-1, 1]."""
        values = np.array([x_amp, y_amp, a_amp], dtype=float)
        for axis, value in zip(AXES, values, strict=True):
            if not (math.isfinite(value) and -1.0 <= value <= 1.0):
                raise ValueError(f"command: {axis}_amp = {value!r} is outside [-1, 1]")
        self._command = values
        self._stopping = False
        self.heading_rad = 0.0

    def start(self) -> None:
        """Cancel a stop(): the envelope ramps back up (commands stay zero until given)."""
        self._stopping = False

    def stop(self) -> None:
        """Zero the commands; the envelope ramps down once the amplitudes have decayed."""
        self._command = np.zeros(3)
        self._stopping = True

    @property
    def stopped(self) -> bool:
        return self._stopping and self.envelope == 0.0

    def perturb_phases(self, offsets_rad: Mapping[str, float]) -> None:
        """Shift oscillator phases by {name: rad} (a kick); Eq. 1's coupling pulls them back."""
        unknown = sorted(set(offsets_rad) - set(LOCKED_OSCILLATORS))
        if unknown:
            raise ValueError(f"perturb_phases: '{unknown[0]}' is not one of {LOCKED_OSCILLATORS}")
        for name, offset in offsets_rad.items():
            self.oscillators.phases[LOCKED_OSCILLATORS.index(name)] += float(offset)

    def zmp_feedback(self, margin_m: float, dt_s: float) -> None:
        """Eq. 5 slow-down: the ZMP's distance beyond zmp_tolerance_m outside the support
        polygon (margin_m < 0 outside, -inf with no support), low-passed, lowers speed_scale
        in proportion. The scale reaches the feet at the next Eq. 4 update (each step)."""
        p = self.params
        excess = min(ZMP_EXCESS_CAP_M, max(0.0, -margin_m - p.zmp_tolerance_m))
        self.zmp_excess_m += (excess - self.zmp_excess_m) * min(1.0, dt_s / p.zmp_filter_s)
        self.speed_scale = min(1.0, max(p.zmp_min_speed_scale,
                                        1.0 - p.zmp_slow_per_m * self.zmp_excess_m))

    @property
    def phase_error_rad(self) -> float:
        """Largest distance (rad) of a 1:1 oscillator from the configured pattern: each phase
        minus its offset psi_i, against their circular mean. 0 when locked."""
        n = len(LOCKED_OSCILLATORS)
        psi = np.array([self.params.phase_offsets_rad[k] for k in LOCKED_OSCILLATORS])
        shifted = self.oscillators.phases[:n] - psi
        mean = math.atan2(float(np.sin(shifted).mean()), float(np.cos(shifted).mean()))
        return float(np.abs(np.angle(np.exp(1j * (shifted - mean)))).max())

    @property
    def coupling_rate_rad_s(self) -> float:
        """Largest |sum_j K_ij sin(theta_j - theta_i - phi_ij)| of Eq. 1 now (rad/s)."""
        net = self.oscillators
        return float(np.abs(net.derivative(net.phases) - net.omega).max())

    # --- state for logging
    @property
    def phases(self) -> dict[str, float]:
        """Oscillator phases wrapped to [0, 2 pi)."""
        wrapped = np.mod(self.oscillators.phases, 2.0 * math.pi)
        return dict(zip(OSCILLATORS, wrapped.tolist(), strict=True))

    @property
    def amplitudes(self) -> dict[str, float]:
        """Current normalised amplitudes (x, y, a) in [-1, 1]."""
        frac = self._half_cycle_fraction()
        current = self._amp_from + (self._amp_to - self._amp_from) * frac
        return dict(zip(AXES, current.tolist(), strict=True))

    def log_values(self) -> dict[str, float]:
        """Flat numbers for a log row: time, phases, amplitudes, commands, envelope, feet."""
        row = {"time_s": self.time_s, "envelope": self.envelope}
        row |= {f"phase_{k}_rad": v for k, v in self.phases.items()}
        row |= {f"amp_{k}": v for k, v in self.amplitudes.items()}
        row |= {f"cmd_{k}": float(v) for k, v in zip(AXES, self._command, strict=True)}
        for side, (x, y, z, yaw) in self.foot_poses.items():
            row |= {f"{side}_foot_x_m": x, f"{side}_foot_y_m": y, f"{side}_foot_z_m": z}
            row[f"{side}_foot_yaw_rad"] = yaw
        return row

    # --- stepping
    def step(self, dt_s: float | None = None,
             gyro_rad_s: tuple[float, ...] | None = None) -> dict[str, float]:
        """Advance the CPG by dt_s (default: the control tick); joint targets for all joints.

        gyro_rad_s: the trunk's (roll, pitch) rates for the balance feedback, and optionally
        its yaw rate for the heading hold (None = none).
        """
        dt = self.params.tick_s if dt_s is None else float(dt_s)
        if not (math.isfinite(dt) and dt > 0.0):
            raise ValueError(f"step: dt_s = {dt_s!r} must be a positive time")
        self.oscillators.step(dt)
        self.time_s += dt
        if gyro_rad_s is not None and len(gyro_rad_s) == 3:
            self.heading_rad += gyro_rad_s[2] * dt
        self._update_amplitudes()
        self._update_envelope(dt)
        self.foot_poses = {side: self._foot_pose(side, self.envelope) for side in SIDES}
        targets = self._joint_targets(self.foot_poses, self.envelope)
        if gyro_rad_s is not None:
            self._add_balance(targets, *gyro_rad_s[:2])
        return self._with_servo_lead(targets, dt)

    def _with_servo_lead(self, targets: dict[str, float], dt: float) -> dict[str, float]:
        """targets + servo_lead_s * (their change over this tick) / dt; the first tick has no
        previous targets, and a constant target (the standing pose) gets no lead."""
        previous, self._previous_targets = self._previous_targets, dict(targets)
        lead = self.params.servo_lead_s
        if previous is None or lead == 0.0:
            return targets
        legs = self.body.leg_joints
        return {name: q + lead * (q - previous[name]) / dt if name in legs else q
                for name, q in targets.items()}

    def _add_balance(self, targets: dict[str, float], roll_rate: float, pitch_rate: float
                     ) -> None:
        """Counter the body's rotation rates with both legs (a positive roll joint offset
        rolls the trunk back against a positive roll rate, likewise for pitch)."""
        p = self.params
        offsets = {HIP_ROLL: p.balance_hip_roll_s * roll_rate,
                   ANKLE_ROLL: p.balance_ankle_roll_s * roll_rate,
                   KNEE: p.balance_knee_s * pitch_rate,
                   ANKLE_PITCH: p.balance_ankle_pitch_s * pitch_rate}
        for side in SIDES:
            leg = self.body.legs[side]
            for index, offset in offsets.items():
                targets[leg[index]] += offset

    def standing_pose(self) -> dict[str, float]:
        """Joint targets with the gait envelope at zero (the pose walking starts from)."""
        feet = {side: self._foot_pose(side, 0.0) for side in SIDES}
        return self._joint_targets(feet, 0.0)

    # --- internals
    def _left_leg_phase(self) -> float:
        return float(self.oscillators.phases[0])

    def _half_cycle_index(self) -> int:
        return math.floor(self._left_leg_phase() / math.pi)

    def _half_cycle_fraction(self) -> float:
        ratio = self._left_leg_phase() / math.pi
        return min(1.0, max(0.0, ratio - self._half_cycle))

    def _update_amplitudes(self) -> None:
        """Eq. 4 at each half-cycle boundary (sin of the leg phases is 0: feet mid-swing/stance)."""
        index = self._half_cycle_index()
        while self._half_cycle < index:
            self._half_cycle += 1
            self._amp_from = self._amp_to
            targets = self._command * self.speed_scale
            targets[2] = targets[2] if self._command[2] != 0.0 else self._heading_turn()
            self._amp_to = np.array(
                [
                    eq4_update(u, c, self.params.alpha, self.params.beta)
                    for u, c in zip(self._amp_to, targets, strict=True)
                ]
            )

    def _heading_turn(self) -> float:
        """Heading hold's turn amplitude: against the yaw since the command, capped; 0 when
        not walking (a stop() keeps the heading it has)."""
        if self._stopping:
            return 0.0
        p = self.params
        return float(np.clip(-p.heading_hold_per_rad * self.heading_rad,
                             -p.heading_hold_max_amp, p.heading_hold_max_amp))

    def _update_envelope(self, dt: float) -> None:
        settled = max(np.abs(self._amp_from).max(), np.abs(self._amp_to).max())
        target = 0.0 if self._stopping and settled < self.params.stop_amplitude else 1.0
        rate = dt / self.params.start_ramp_s
        self.envelope = (
            min(target, self.envelope + rate)
            if target > self.envelope
            else max(target, self.envelope - rate)
        )

    def _foot_pose(self, side: Side, envelope: float) -> tuple[float, float, float, float]:
        """Sole point (x, y, z) in the body frame and foot yaw for one side."""
        p, theta, amps = self.params, self.phases, self.amplitudes
        sign = 1.0 if side == "l" else -1.0
        stride_x, stride_y = amps["x"] * p.x_max_m, amps["y"] * p.y_max_m
        turn = amps["a"] * p.a_max_rad
        leg_phase = theta[f"{side}_leg"]
        x = p.x_offset_m + envelope * oscillator_output(stride_x, leg_phase)
        y = sign * (self.leg.hip_offset_y_m + p.y_offset_m / 2.0) + envelope * (
            oscillator_output(stride_y / 2.0, leg_phase, sign * abs(stride_y) / 2.0)
            + oscillator_output(p.swing_rl_m, theta["sway"])
        )
        stance_z = self.leg.hip_offset_z_m - self.leg.leg_length_m + p.z_offset_m
        z = stance_z + envelope * (
            rectified_lift(theta[f"{side}_lift"], p.foot_height_m, p.dsp_ratio)
            + oscillator_output(p.swing_td_m, theta["bob"], p.swing_td_m)
        )
        yaw = envelope * oscillator_output(turn / 2.0, leg_phase, sign * abs(turn) / 2.0)
        return x, y, z, yaw

    def _joint_targets(
        self, feet: Mapping[str, tuple[float, float, float, float]], envelope: float
    ) -> dict[str, float]:
        """Leg IK of the foot poses, arm swing, and the fixed pose of the other joints."""
        p = self.params
        targets = {name: 0.0 for name in self.body.joint_names} | dict(p.pose_rad)
        stride_x = self.amplitudes["x"] * p.x_max_m
        for side in SIDES:
            x, y, z, yaw = feet[side]
            angles = leg_ik(np.array([x, y, z]), rot_z(yaw), self.leg, side)
            angles[2] -= p.hip_pitch_offset_rad  # trunk leans forward: more hip flexion
            legs = self.body.legs[side]
            targets |= {name: float(a) for name, a in zip(legs, angles, strict=True)}
            swing = oscillator_output(
                p.arm_swing_gain_rad_per_m * stride_x, self.phases[f"{side}_arm"]
            )
            targets[self.body.shoulder_pitch[side]] += envelope * swing
        return targets
