"""Environment config (`conf/env/*.yaml`): floor slope and friction, the chair, physics.

These dataclasses are the Hydra schema of the `env` group; `physics` lives inside `env` so one
group fixes everything the world depends on. Plain mutable dataclasses (Hydra cannot merge
into frozen ones); treat instances as read-only.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from locomo.robots.schema import SchemaError, from_dict, load_yaml_config, to_dict

CONF_ENV_DIR = Path(__file__).resolve().parents[2] / "conf" / "env"


@dataclass
class PhysicsConfig:
    """pybullet settings. `settle_s`: time a freshly placed posture rests under its servos before
    t = 0 (contacts build up, the drop clearance closes)."""

    time_step_s: float = 0.002
    solver_iterations: int = 50
    gravity_mps2: float = 9.81
    settle_s: float = 0.5


@dataclass
class ChairConfig:
    """A box seat standing on the (sloped) floor behind the robot's feet.

    Placement is relative to the seated robot: the seat's front edge is
    `front_edge_ahead_of_hip_mm` ahead of the hip axis (moved back only when the thighs slope
    down so steeply that they would cut into the edge, see locomo.robots.postures)."""

    present: bool = True
    depth_mm: float = 160.0
    width_mm: float = 140.0
    front_edge_ahead_of_hip_mm: float = 15.0
    friction: float = 0.8


@dataclass
class EnvConfig:
    """Floor tilted by `slope_deg` about the robot's lateral axis (positive: the floor rises ahead
    of the toes); `chair_height_mm` is the seat height above the floor, along its normal.
    `init_noise_deg`: uniform noise (seeded by the world's seed) added to every joint angle of a
    posture when it is placed; 0 = exact postures."""

    name: str = "flat"
    chair_height_mm: float = 120.0
    slope_deg: float = 0.0
    friction: float = 0.8
    init_noise_deg: float = 0.0
    chair: ChairConfig = field(default_factory=ChairConfig)
    physics: PhysicsConfig = field(default_factory=PhysicsConfig)

    @classmethod
    def from_dict(cls, data: object) -> EnvConfig:
        env = from_dict(cls, data)
        env.validate()
        return env

    def to_dict(self) -> dict:
        return to_dict(self)

    def validate(self) -> None:
        """Raise SchemaError (one line naming the key) on a value no world can be built from."""
        from locomo.config import MAX_SLOPE_DEG  # the one slope range, shared with the config

        positive = {
            "chair_height_mm": self.chair_height_mm,
            "friction": self.friction,
            "chair.depth_mm": self.chair.depth_mm,
            "chair.width_mm": self.chair.width_mm,
            "chair.friction": self.chair.friction,
            "physics.time_step_s": self.physics.time_step_s,
            "physics.gravity_mps2": self.physics.gravity_mps2,
            "physics.solver_iterations": self.physics.solver_iterations,
        }
        for key, value in positive.items():
            if not value > 0:
                raise SchemaError(f"env.{key}: must be > 0, got {value!r}")
        if not -MAX_SLOPE_DEG <= self.slope_deg <= MAX_SLOPE_DEG:
            raise SchemaError(f"env.slope_deg: must be within {-MAX_SLOPE_DEG:g}.."
                              f"{MAX_SLOPE_DEG:g} deg, got {self.slope_deg!r}")
        non_negative = {"init_noise_deg": self.init_noise_deg,
                        "physics.settle_s": self.physics.settle_s}
        for key, value in non_negative.items():
            if value < 0:
                raise SchemaError(f"env.{key}: must be >= 0, got {value!r}")


def control_substeps(control_dt_s: float, time_step_s: float) -> int:
    """Physics steps per control tick; ValueError unless the tick is a whole number of steps."""
    n = round(control_dt_s / time_step_s)
    if n < 1 or abs(n * time_step_s - control_dt_s) > 1e-9:
        raise ValueError(f"a {time_step_s * 1000:g} ms physics step is not a whole fraction of "
                         f"the robot's {control_dt_s * 1000:g} ms control tick")
    return n


def load_env_config(name_or_path: str | Path) -> EnvConfig:
    """Load `conf/env/<name>.yaml`, or a YAML file at the given path."""
    return load_yaml_config(EnvConfig, name_or_path, CONF_ENV_DIR, "env")
