"""Sweeps: many one-environment jobs launched by Hydra (joblib, Ray or SLURM), one summary.

- manifest: the sweep's job list (`sweep.json`, written by the locomo sweeper) and each job's
  record (`job.json`, written when the job ends).
- cores: how many jobs of a sweep share this machine's cores.
- callback: the Hydra callback (cores per job, progress, job records, summary, exit status).
- summary: at the end of a sweep, `rows` (the table), `register` (its lake dataset) and
  `render` (summary.md/.html and the plots).

Kept free of heavy imports: Hydra imports the sweeper plugin, and with it `manifest`, at start-up.
"""
