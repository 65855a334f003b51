# Perturbation suite (schema: locomo.sim.perturb.PerturbationSuite). Names carry no dots, so a
# command line can override any entry (perturbations.evaluation.mass_105pct.mass_scale=1.1).
# Every perturbation is relative to the experiment's nominal world: *_scale multiplies the
# nominal value, init_noise_deg adds start-posture noise (uniform, per joint) seeded by `seed`.
#
# evaluation: fixed by issue 14 so that nobody picks an easy set; used only to report
#   (environments.*.robust in metrics.json, Table I robust). Never accept or tune on it.
# acceptance: what searches and tuning may use. Each entry lies on an axis the evaluation set
#   probes, at a value the evaluation set does not use (disjoint values, disjoint seeds), at
#   or nearer nominal: low and high friction (slip, chatter), a finer step and more solver
#   iterations (motions that only hold at one integrator setting), start noise with its own
#   seed, and a heavier robot with weaker servos (torque margin). See docs/robustness.md.
defaults:
  - /schema/perturbations/suite@_here_
name: default
acceptance:
  friction_85pct: {friction_scale: 0.85}
  friction_115pct: {friction_scale: 1.15}
  solver_iterations_150pct: {solver_iterations_scale: 1.5}
  time_step_67pct: {time_step_scale: 0.6666666666666666}
  start_noise_seed11: {init_noise_deg: 0.6, seed: 11}
  mass_103pct_torque_93pct: {mass_scale: 1.03, torque_scale: 0.93}
evaluation:
  friction_75pct: {friction_scale: 0.75}
  friction_125pct: {friction_scale: 1.25}
  solver_iterations_200pct: {solver_iterations_scale: 2.0}
  time_step_50pct: {time_step_scale: 0.5}
  start_noise_seed101: {init_noise_deg: 0.5, seed: 101}
  start_noise_seed102: {init_noise_deg: 0.5, seed: 102}
  mass_105pct: {mass_scale: 1.05}
  torque_90pct: {torque_scale: 0.9}
