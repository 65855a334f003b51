"""A worker builds what is per robot (page library, walking defaults, the walker's body) once,
not once per run; each walk still gets a walker of its own, so runs stay bit-identical."""

from __future__ import annotations

import pickle
from dataclasses import replace

import numpy as np
import pytest
from omegaconf import OmegaConf

from locomo import parallel
from locomo.config import compose_config
from locomo.motions import runs
from locomo.motions.cpg import WalkerBody
from locomo.motions.runner import Trace
from locomo.motions.runs import RunTask, simulate_run
from locomo.sim.world import World


def test_two_walks_of_one_robot_build_its_body_once(monkeypatch: pytest.MonkeyPatch) -> None:
    cfg = compose_config(["+experiment=walk", "robot=op3"])
    robot, env = OmegaConf.to_object(cfg.robot), OmegaConf.to_object(cfg.env)
    motion = OmegaConf.to_object(cfg.motion)
    short = replace(motion.walk_runs["forward"], duration_s=0.1, stop_s=0.0)
    motion = replace(motion, walk_runs={"forward": short})
    task = RunTask("walk", "forward", robot, env, motion, cfg.seed)
    built: list[str] = []
    from_spec = WalkerBody.from_spec.__func__

    def counted(cls: type[WalkerBody], spec: object) -> WalkerBody:
        built.append(spec.name)
        return from_spec(cls, spec)

    monkeypatch.setattr(WalkerBody, "from_spec", classmethod(counted))
    own = parallel.Resources()  # a fresh process's resources: nothing built yet
    monkeypatch.setattr(parallel, "_PROCESS_RESOURCES", own)
    tables = []
    # The second task arrives as a worker gets it: unpickled, equal but not the same objects.
    for each in (task, pickle.loads(pickle.dumps(task))):
        trace = Trace(robot.joint_names)
        with World(each.robot, each.env, seed=each.seed) as world:
            simulate_run(each, world, trace)
        tables.append(trace.columns)
    assert built == ["op3"]
    assert tables[0].keys() == tables[1].keys()
    for key, column in tables[0].items():
        assert np.asarray(column).tobytes() == np.asarray(tables[1][key]).tobytes(), key
    other_walk = replace(motion, walk={**motion.walk, "period_ms": 700})
    assert runs.robot_runs(robot, other_walk) is not runs.robot_runs(robot, motion)
    own.close()
