"""ebt from Python: check, run, sweep, enumerate and draw extended Behavior Trees.

The functions are named after the ``ebt`` commands and take the command line's
flags as keyword arguments (``world=``, ``set=``, ``seed=``, ``runtime=``,
``max_time=``, ...). They call the same library as the ``ebt`` binary, so the
same seed gives the same numbers through both. docs/python.md shows the API by
example.

Bare numbers are SI, as on the command line: ``set={"misalignment": 0.0015}``
and ``set={"misalignment": "1.5mm"}`` say the same thing.
"""

from ._native import Diagnostic, EbtError, InputError, __version__
from ._check import check
from ._run import RunResult, Trace, run
from ._static import Enumeration, enumerate, tree
from ._sweep import Bin, SweepResult, TrialRecord, sweep

__all__ = [
    "Bin",
    "Diagnostic",
    "EbtError",
    "Enumeration",
    "InputError",
    "RunResult",
    "SweepResult",
    "Trace",
    "TrialRecord",
    "__version__",
    "check",
    "enumerate",
    "run",
    "sweep",
    "tree",
]
