# Shared set-up: validate the whole configuration before any job runs, and helpers.
import sys
from pathlib import Path

sys.path.insert(0, str(Path(workflow.basedir) / "src"))

from snakemake.exceptions import WorkflowError
from wahwah.configtools import ConfigError
from wahwah.runconfig import validate_run_config

try:
    RUN, DEVICE_RAW = validate_run_config(config, workflow.configfiles or ["config/config.yaml"])
except ConfigError as exc:
    raise WorkflowError(f"invalid configuration: {exc}") from None
config.update(RUN)

BIAS_POINTS = RUN["bias_points"]
THETA_FILES = {"pi": "pi", "pi2": "pi/2"}  # file-name wildcard -> theta
ALL_TARGETS = []  # each stage adds what `rule all` builds
SCORECARD_PARTS = []  # each stage adds its scorecard rows (tidy CSV)


def src(*modules):
    """The library modules a rule depends on: code edits rerun exactly what they affect."""
    return [f"src/wahwah/{m}.py" for m in ("__init__", "io") + modules]


localrules:
    all,


wildcard_constraints:
    bias=r"\d+",
    theta="pi|pi2",
