"""The exceptions of the bogie module (raised by its C++ side as by the `bogie` command).

InputError       a malformed or out-of-range scenario, model, parameter, profile or table file,
                 an unknown key or value (the command's exit status 1); ``file`` and ``line``
                 name where, when known.
DerailmentError  a wheel left the contact table (exit status 3); ``time_s`` and ``wheelset``.
SolverError      Newton or the time integrator failed, or a search found nothing (exit status 4).
"""


class BogieError(Exception):
    """Base class of bogie's errors."""


class InputError(BogieError, ValueError):
    def __init__(self, message, file=None, line=0):
        super().__init__(message)
        self.file = file
        self.line = line


class DerailmentError(BogieError):
    def __init__(self, message, time_s=float("nan"), wheelset="", result=None):
        super().__init__(message)
        self.time_s = time_s
        self.wheelset = wheelset
        self.result = result  # the outputs up to the derailment (bogie.simulate), or None


class SolverError(BogieError):
    def __init__(self, message, time_s=float("nan"), result=None):
        super().__init__(message)
        self.time_s = time_s
        self.result = result
