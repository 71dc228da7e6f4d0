"""The two kinds of failure nhms distinguishes (docs/interfaces.md, exit codes 2 and 3)."""

from __future__ import annotations

from typing import Any, Optional


class InputError(ValueError):
    """Bad input: a flag, model, config, scenario or array the library refuses.

    The message is the one line the programs print before they exit with code 2, naming the
    thing and what is wrong with it, e.g. ``models/nhms.xml: custom numeric 'beta' must be > 0``.
    """


class RunFault(RuntimeError):
    """A fault at run time (the programs' exit code 3): the plant's state stopped being finite,
    a controller's command did, or a controller written in Python raised.

    Attributes:
        time: the simulation time the plant was left at, s (None where no plant ran).
        state: the plant's last finite state, a dict of floats in SI (t, y, v, z, x_v, w_v,
            p_a, p_b, f_friction, f_hydraulic); for a plant of several cylinders a dict of such
            dicts by cylinder name. None where no plant ran.

    A controller written in Python that raised is the fault's ``__cause__``, with its traceback.
    """

    def __init__(self, message: str, time: Optional[float] = None,
                 state: Optional[dict[str, Any]] = None) -> None:
        super().__init__(message)
        self.time = time
        self.state = state
