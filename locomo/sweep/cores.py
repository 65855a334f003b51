"""How many jobs of a sweep run at once on one machine, so each job's simulation pool takes
only its share of the cores (the pool's default size is cores // $LOCOMO_PARALLEL_JOBS)."""

from __future__ import annotations

from omegaconf import DictConfig, OmegaConf

JOBLIB_LAUNCHER = "hydra_plugins.hydra_joblib_launcher.joblib_launcher.JoblibLauncher"
RAY_LAUNCHER = "hydra_plugins.locomo_ray_launcher.ray_launcher.RayLauncher"


def concurrent_jobs(launcher: DictConfig, n_sweep_jobs: int | None, cores: int) -> int:
    """Jobs sharing `cores` at once under this `hydra.launcher` config (at most the sweep's
    job count when known).

    joblib: n_jobs (negative: cores + 1 + n_jobs, as joblib counts). Ray: as many as fit when
    each takes `ray.remote.num_cpus`. Others (basic: one at a time; SLURM: each job owns the
    cores of its allocation, which the pool already sees): 1.
    """
    target = OmegaConf.select(launcher, "_target_", default="")
    if target == JOBLIB_LAUNCHER:
        n_jobs = OmegaConf.select(launcher, "n_jobs", default=1) or 1
        running = n_jobs if n_jobs > 0 else cores + 1 + n_jobs
    elif target == RAY_LAUNCHER:
        per_job = OmegaConf.select(launcher, "ray.remote.num_cpus", default=1) or 1
        running = int(cores // per_job)
    else:
        running = 1
    if n_sweep_jobs:
        running = min(running, n_sweep_jobs)
    return max(1, running)
