# @package _global_
# Paper 1: HOAP-1 stands up from a chair. Guideposts are learned once on the training chair
# (train_env: 120 mm, flat) and used without re-learning in five environments.
defaults:
  - override /robot: hoap1
  - override /env: chair
  - override /train_env: chair
  - override /motion: standup
  - override /learner: c45
  - override /search: dfs

experiment: paper1
report: paper1
pipeline: [generate, slice, learn, search, evaluate]
environments:
  chair_100: {chair_height_mm: 100, slope_deg: 0}
  chair_120: {chair_height_mm: 120, slope_deg: 0}
  chair_140: {chair_height_mm: 140, slope_deg: 0}
  slope_+10: {chair_height_mm: 120, slope_deg: 10}
  slope_-10: {chair_height_mm: 120, slope_deg: -10}
