"""The one exception type the lake raises for bad input, bad data and failed checks."""


class LakeError(RuntimeError):
    """A lake operation failed; the message is one line naming the dataset, file or value."""
