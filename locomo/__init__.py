"""locomo: declarative humanoid motion experiments with a data lake."""

__version__ = "0.1.0"
