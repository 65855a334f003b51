"""Keyframe tuning in simulation: re-derive motion pages by optimising their parameters.

`python -m locomo.tuning.pages conf/tuning/<name>.yaml` runs a cross-entropy search over the
parameters the tuning config names and writes the best page(s) as YAML (see docs/paper2.md).
"""
