"""The exceptions paraload raises (the C++ module raises these too)."""


class InputError(ValueError):
    """An input refused: a deck or case file that does not read, or a value set
    by ``case[path] = ...`` that the case file's checks refuse.

    ``problems`` holds each problem's message, as the command line prints it
    (``FILE:line N: key: expected ..., found ...``)."""

    def __init__(self, message, problems):
        super().__init__(message)
        self.problems = list(problems)


class NumericalFailure(RuntimeError):
    """A run that failed numerically (a state grown beyond physical bounds, an
    integrator that could not go on).

    ``time`` is when the failure was detected [s]; ``state`` the last accepted
    state (``{"time", "forebody": {...}, "decelerator": {...}}``, SI, radians);
    ``result`` the Result as far as the run went."""

    def __init__(self, message, time, state, result):
        super().__init__(f"numerical failure at T = {time} s: {message}")
        self.message = message
        self.time = time
        self.state = state
        self.result = result
