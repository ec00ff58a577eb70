"""Import cost of the workflow's jobs: a table, scorecard or figure job starts a Python process, so a heavy
module that such a job never calls is imported where it is used (scipy.stats 0.6 s, scipy.integrate 0.4 s,
scipy.optimize 0.3 s per process: half the start-up of the ~100 small jobs of a run)."""

import subprocess
import sys

import pytest

# the modules behind the RB tables and figures, the scorecard, the QPT tables and every job's device and gates
LIGHT = ["wahwah.analysis.rb", "wahwah.analysis.rb_tables", "wahwah.analysis.coherence", "wahwah.figures.rb",
         "wahwah.report.scorecard", "wahwah.experiments.qpt_budget", "wahwah.physics.pulses", "wahwah.control.gates",
         "wahwah.physics.device", "wahwah.io"]
HEAVY = ["scipy.stats", "scipy.integrate", "scipy.optimize"]


@pytest.mark.parametrize("module", LIGHT)
def test_a_light_module_does_not_import_what_it_only_calls(module):
    code = f"import sys, {module}; print(' '.join(m for m in {HEAVY!r} if m in sys.modules))"
    loaded = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
    assert loaded == [], f"{module} imports {loaded} at import time"


def test_the_lazy_fits_still_fit():
    """The fits whose scipy import moved inside them still run (a lazy import that fails shows only when called)."""
    import numpy as np

    from wahwah.analysis.rb import fit_decay
    from wahwah.analysis.rb_tables import linear_extrapolation

    n = np.arange(0, 60, 3.0)
    fit = fit_decay(n, 0.5 * np.exp(-0.02 * n) + 0.5, "standard")
    assert fit["alpha"] == pytest.approx(0.02, rel=1e-6)
    line = linear_extrapolation([10, 20, 30, 40], [0.01, 0.02, 0.03, 0.04], [0.009, 0.019, 0.029, 0.039],
                                [0.011, 0.021, 0.031, 0.041])
    assert line["intercept"] == pytest.approx(0.0, abs=1e-9) and line["intercept_ci_low"] < 0 < line["intercept_ci_high"]
