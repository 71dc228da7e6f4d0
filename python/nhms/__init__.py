"""nhms from Python: the servo-valve hydraulic cylinder with LuGre friction on MuJoCo, the seed
paper's cascade controllers, closed-loop runs and sweeps, a controller written in Python in the
loop, and a Gymnasium environment (nhms.gym). docs/python.md says it all; in short::

    import nhms
    print(nhms.run().summary)              # the paper scenario, every controller
    plant = nhms.Plant()                   # the shipped model
    plant.step(1.0, periods=200)           # 1 V held for 1 s
    rows = nhms.sweep("config/sweeps/mass_bulk.yaml", jobs=2)

Bad input raises :class:`InputError` (a ValueError) with the programs' one-line message; a
fault at run time raises :class:`RunFault` with the time and the last finite state.
The LCM message types (``from nhms import sensor_t``) are lcm-gen's, as for nhms's programs.
"""

import pathlib as _pathlib

from . import _nhms

# An installed package carries its models and configs (the wheel's nhms/data/); a build tree
# finds them in the source tree as nhms's programs do.
_data = _pathlib.Path(__file__).resolve().parent / "data"
if _data.is_dir():
    _nhms.use_project_files_from(str(_data))

from ._errors import InputError, RunFault  # noqa: E402
from ._plant import STATE_FIELDS, Cylinder, Plant, Quantity, SensorSample  # noqa: E402
from ._controllers import (  # noqa: E402
    ControllerInfo, Controller, ControlOutput, Sample, controllers)
from ._run import ControllerRun, RunResult, run  # noqa: E402
from ._sweep import SweepRows, sweep  # noqa: E402

__all__ = [
    "InputError", "RunFault", "STATE_FIELDS", "Cylinder", "Plant", "Quantity", "SensorSample",
    "ControllerInfo", "Controller", "ControlOutput", "Sample", "controllers", "ControllerRun",
    "RunResult", "run", "SweepRows", "sweep",
]

# lcm-gen appends the message types' imports below.
