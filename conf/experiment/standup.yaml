# @package _global_
# Paper 1's pipeline for one environment, `env` (e.g. env.slope_deg=7 or env.chair_height_mm=90);
# the training library and the guideposts are the paper-1 ones, reused from the lake.
defaults:
  - override /robot: hoap1
  - override /train_env: chair
  - override /motion: standup
  - override /learner: c45
  - override /search: dfs

experiment: standup
report: paper1
pipeline: [generate, slice, learn, search, evaluate]
