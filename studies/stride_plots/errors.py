"""The one exception of the plotting package: bad input, named by file and line or key."""


class InputError(Exception):
    """Bad input; the message names the file and, where known, the line or key."""
