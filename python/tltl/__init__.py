"""tltl: TLTL task specs compiled to robustness kernels, called on numpy arrays.

    spec = tltl.compile("examples/arm2d/task1.tltl")
    spec.phi1(states)           # (n, 8) -> float; (count, n, 8) -> (count,) via the batch kernel
    spec.phi1.grad(states)      # (value, gradient shaped like states)
    spec.phi1.smooth(states, beta=10.0), spec.phi1.smooth_grad(states, beta=10.0)
    spec.phi1.signal(states), spec.phi1.prefix(states)   # rho of every suffix / prefix
    spec.phi1.explain(states)   # the atom, step and sign that decided the value
    m = spec.phi1.monitor(); m.push(row)   # online: rho of the rows so far

See docs/python.md."""

from ._config import VERSION as __version__
from ._errors import CompilerError, CompilerNotFoundError, SpecError
from ._reward import RobustnessReward
from ._spec import Atom, Diagnostic, Field, Spec, check, compile, interpret
from ._tltl import Explanation, Formula, Monitor

__all__ = ["Atom", "CompilerError", "CompilerNotFoundError", "Diagnostic", "Explanation", "Field",
           "Formula", "Monitor", "RobustnessReward", "Spec", "SpecError", "check", "compile",
           "interpret"]
