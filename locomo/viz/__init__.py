"""rerun replays of lake episodes: `python -m locomo.viz DATASET_ID [--episode N] [--out F.rrd]`.

    from locomo.viz import load_episode, write_rrd
    episode = load_episode(lake.open(dataset_id), "standup")
    write_rrd(episode, Path("standup.rrd"))

`write_run_replays` writes one `.rrd` per evaluate/locomote episode of a pipeline run into the
run directory (`viz.rerun=true`). See docs/viz.md.
"""

from locomo.viz.episode import Episode, episode_names, load_episode, pick_episode
from locomo.viz.recording import blueprint, log_episode, spawn_viewer, write_rrd
from locomo.viz.runs import REPLAYS_DIR, write_run_replays

__all__ = [
    "REPLAYS_DIR",
    "Episode",
    "blueprint",
    "episode_names",
    "load_episode",
    "log_episode",
    "pick_episode",
    "spawn_viewer",
    "write_rrd",
    "write_run_replays",
]
