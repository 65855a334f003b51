"""Whether the search's optimiser fallback (locomo.search.optimiser.cem, search.optimiser_replays)
is the probe of docs/scripts/map_feasibility.py: both run on the probe's cell with the probe
run's seed and replay budget, and their best motions and replay counts compared bit for bit.
Quoted in docs/paper1.md ("Why the search misses the probe's motion").

    python docs/scripts/optimiser_same_as_probe.py CHAIR_HEIGHT_MM SLOPE_DEG BEST_JSON
    python docs/scripts/optimiser_same_as_probe.py 80 0 \
        runs/2026-12-18/map_feasibility/chair_80_slope_+0_hold_seed2/best.json
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
import map_feasibility  # noqa: E402  (the probe's cell set-up)

from locomo.search.optimiser import cem  # noqa: E402

USAGE = "usage: optimiser_same_as_probe.py CHAIR_HEIGHT_MM SLOPE_DEG BEST_JSON"


def main(height_mm: float, slope_deg: float, best_json: Path) -> None:
    probe = json.loads(best_json.read_text())
    args = probe["args"]
    if args["start"] != "hold" or int(args["population"]) != 16 or int(args["elites"]) != 4 \
            or float(args["sigma_deg"]) != 20.0:
        raise SystemExit(f"{best_json}: not a run at the optimiser's settings ({args})")
    cell = map_feasibility.cell_for(height_mm, slope_deg)
    found = cem(map_feasibility.space_of(cell), cell.acceptance, int(args["max_replays"]),
                int(args["seed"]), iterations=int(args["iterations"]))
    same_x = np.array_equal(found.best_x, np.array(probe["best_x_rad"]))
    print(json.dumps({"cell": cell.name, "seed": int(args["seed"]),
                      "probe": {"accepted": probe["accepted"], "replays": probe["replays"]},
                      "optimiser": {"accepted": found.accepted, "replays": found.replays},
                      "best_x_identical": bool(same_x)}))


if __name__ == "__main__":
    if len(sys.argv) != 4:
        raise SystemExit(USAGE)
    main(float(sys.argv[1]), float(sys.argv[2]), Path(sys.argv[3]))
