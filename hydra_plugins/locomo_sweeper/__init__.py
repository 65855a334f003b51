"""Hydra sweeper `hydra/sweeper=locomo`: Hydra's basic sweeper (same `params`, same grid),
except that every job runs whatever the others do (see sweeper.py)."""
