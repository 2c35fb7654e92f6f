"""sptune from Python: scenarios, closed-loop simulations and design problems.

The C++ core (the same code as the ``sptune`` command) does the work; this
package is a thin layer over its extension module ``sptune._core``::

    import sptune
    s = sptune.Scenario.preset("simulate")
    run = sptune.simulate(s, seed=1)
    run.metrics["effort"]["chattering"], run.trace["pose"][:, 0]

    problem = sptune.DesignProblem(sptune.Scenario.preset("design"))
    F, G = problem.evaluate(X)        # X: (n, problem.dimension) genes

    run = sptune.design(sptune.Scenario.preset("examples/robust_task_ismc"))
    run.gains, run.front_objectives, run.out_of_sample
    check = sptune.verify(sptune.Scenario("scenarios/thesis/verify_task_ismc.json"),
                          controller=run.gains, delay=1)
    check.failure_probability, check.failure_interval

Bad input raises :class:`sptune.InputError` (a ``ValueError``) with the
message the command line prints.
"""

import os as _os

# Idle OpenMP workers sleep instead of spinning between evaluate() calls, as
# the sptune command arranges for itself (read when the runtime loads).
_os.environ.setdefault("OMP_WAIT_POLICY", "passive")

from sptune._core import (  # noqa: F401  (the public API)
    DesignProblem,
    DesignRun,
    InputError,
    Scenario,
    Simulation,
    Verification,
    __version__,
    design,
    reproduce,
    simulate,
    studies,
    verify,
)

__all__ = ["DesignProblem", "DesignRun", "InputError", "Scenario", "Simulation", "Verification", "__version__",
           "design", "reproduce", "simulate", "studies", "verify"]
