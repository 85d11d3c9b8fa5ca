"""The exceptions of the tandem module."""

import re

__all__ = ["TandemError", "InputError", "AnalysisError"]

_VALUE = re.compile(r"\bvalue (\S+)")
_RANGE = re.compile(r"(?:range|in) ([\[(][^\])]*[\])])")


class TandemError(Exception):
    """Base class of the engine's errors."""


class InputError(TandemError, ValueError):
    """Bad input: a config value, a missing or unknown key, an input out of its range.

    ``pointer`` is the JSON pointer into the config (``/wing_placement/area_ratio``; empty when
    the error is about the config as a whole), ``message`` the text without it; ``value`` and
    ``range`` are the value given and the allowed range (as text, ``[0.1, 10]``) when the message
    names them, else None. ``str(error)`` is the CLI's message: ``pointer: message``.
    """

    def __init__(self, message, pointer="", value=None, range=None):
        self.pointer = pointer
        self.message = message
        if value is None:
            match = _VALUE.search(message)
            if match:
                text = match.group(1)
                try:
                    value = float(text)
                except ValueError:
                    value = text
        if range is None:
            match = _RANGE.search(message)
            if match:
                range = match.group(1)
        self.value = value
        self.range = range
        super().__init__(f"{pointer}: {message}" if pointer else message)

    def __reduce__(self):
        return (type(self), (self.message, self.pointer, self.value, self.range))


class AnalysisError(TandemError, RuntimeError):
    """A design that could not be evaluated: it did not converge, or a discipline failed.

    ``status`` is the solver's status (max_iterations, stalled, diverged, non_finite,
    analysis_failed), ``component`` the discipline that failed (for analysis_failed), and
    ``iterations`` the fixed-point passes run.
    """

    def __init__(self, message, status="analysis_failed", component="", iterations=0):
        self.status = status
        self.component = component
        self.iterations = iterations
        self.message = message
        super().__init__(message)

    def __reduce__(self):
        return (type(self), (self.message, self.status, self.component, self.iterations))
