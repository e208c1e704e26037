"""The one base of every error a user can cause: a bad path, config, name, policy file or replay.

The command line prints such an error as one line and exits with status 2; anything else is a bug and
keeps its traceback. Each subclass also derives from the builtin it replaced (ValueError, RuntimeError),
so callers that caught those still do.
"""


class RobosoccerError(Exception):
    """Something the user gave or asked for that robosoccer refuses, with a message that says why."""
