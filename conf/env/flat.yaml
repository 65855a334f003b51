# Flat floor, no chair (walking, crawling, get-up motions).
# Schema: locomo.sim.config.EnvConfig (SI units unless a key says mm/deg).
defaults:
  - /schema/env/env@_here_
name: flat
chair_height_mm: 120.0
# Floor tilt about the robot's lateral axis; positive = the floor rises ahead of the toes.
slope_deg: 0.0
friction: 0.8
# Uniform joint-angle noise when a posture is placed (seeded by the run's seed); 0 = exact.
init_noise_deg: 0.0
chair:
  present: false
  depth_mm: 160.0
  width_mm: 140.0
  # Seat front edge relative to the seated robot's hip axis (moved back only if the thighs
  # slope down so steeply that they would cut into it; see docs/robots.md).
  front_edge_ahead_of_hip_mm: 15.0
  friction: 0.8
physics:
  time_step_s: 0.002
  solver_iterations: 50
  gravity_mps2: 9.81
  settle_s: 0.5
