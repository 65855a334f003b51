"""A World whose physics blows up on cue, shared by the blow-up tests of generation (tests/sim)
and of the search (tests/search)."""

from __future__ import annotations

import math

import pybullet as p

from locomo.sim import World


class BlowingUp(World):
    """A world whose base velocity turns NaN before the physics of tick `blow_up_tick` after
    `ticks` is set to 0 (None: never, e.g. while its postures settle). A subclass sets
    another tick."""

    blow_up_tick = 40
    ticks: int | None = None

    def step_physics(self) -> None:
        if self.ticks is not None:
            self.ticks += 1
            if self.ticks == self.blow_up_tick:
                p.resetBaseVelocity(self.body, [math.nan] * 3, [0.0] * 3,
                                    physicsClientId=self.client_id)
        super().step_physics()
