"""generate builds each motion's `ticks` rows where the motion ran (a worker): the rows, label
and stop are those the main process built from the whole recording before."""

from __future__ import annotations

from benchmarks.training import training_tasks
from locomo.episodes import run_standup, ticks_frame
from locomo.stages.generate import generate_motion


def test_a_generated_motion_carries_its_ticks_rows_label_and_stop() -> None:
    task = training_tasks(1)[0]
    names = task.robot.joint_names
    made = generate_motion(names, None, (7, task))
    result = run_standup(task)
    assert made.ticks.equals(ticks_frame(7, result.recording, names))
    assert (made.outcome, made.stop, made.mcap) == (result.outcome, result.stop, None)
    assert made.stop_t_ms == round(result.recording.t_s[-1] * 1000)
    assert made.ticks["episode_index"].unique().to_list() == [7]
