"""The floor force over every physics step, not only the one a control tick stores.

A tick stores the robot-floor normal force of its last physics step (1 of 8 at the 1 ms step),
so an impact that lasts one physics step is seen on a tick only when it falls there. A search
that scores only the stored ticks can keep a page whose plants spike between them (the
backward crawl: 2.0 BW stored, 7.5 BW over every step, docs/paper2.md). `StepPeakWorld` keeps,
per control tick, the largest floor force of its physics steps; `with_step_peaks` adds those
to a trace as their own column, which the crawl figures' peak and impacts over a limit judge
(locomo.motions.mode_metrics.FLOOR_STEP_PEAK_KEY).
"""

from __future__ import annotations

import math
from typing import Any

from locomo.motions.mode_metrics import FLOOR_STEP_PEAK_KEY
from locomo.motions.runner import floor_contacts
from locomo.sim.world import World


class StepPeakWorld(World):
    """A World that also records, per control tick, the largest robot-floor normal force (N)
    over the tick's physics steps (summed over contact points as the meter sums them)."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.step_peak_n: list[float] = []

    def step_physics(self) -> None:
        """World's stepping one physics step at a time, so the floor counters (physics_steps,
        physics_cpu_s: the stepSimulation calls only) count them as for any World, and the
        floor force is read after each. The torque servo model counts its place in the tick
        itself (ServoBank.drive), so it runs the same law here as in World."""
        substeps, self.substeps = self.substeps, 1
        peak_n = 0.0
        try:
            for _ in range(substeps):
                super().step_physics()
                peak_n = max(peak_n, self.floor_force_n())
        finally:
            self.substeps = substeps
        self.step_peak_n.append(peak_n)

    def floor_force_n(self) -> float:
        """The robot-floor normal force (N) now, summed over contact points."""
        return math.fsum(c[9] for c in floor_contacts(self))


def with_step_peaks(columns: dict[str, list[Any]], step_peak_n: list[float]
                    ) -> dict[str, list[Any]]:
    """The trace's columns with the per-tick peaks over every physics step added as
    FLOOR_STEP_PEAK_KEY (the crawl's peak and impacts judge it; force_floor_n, the last
    step's, stays for what compares it with that step's foot loads); `step_peak_n` holds one
    value per tick of the trace, in order."""
    ticks = len(columns["force_floor_n"])
    if len(step_peak_n) != ticks:
        raise ValueError(f"with_step_peaks: {len(step_peak_n)} physics-step peaks for {ticks} "
                         "ticks (record from the trace's first tick)")
    return {**columns, FLOOR_STEP_PEAK_KEY: list(step_peak_n)}
