# Paper 1's training motion library: seated -> middle posture -> standing in duration_ms,
# 477 middle postures (symmetric hip/knee/ankle pitch), arms held. Schema and meanings:
# locomo/motions/standup.py (StandupLibraryConfig).
defaults:
  - /schema/motion/standup@_here_
