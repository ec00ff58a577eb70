# Shared set-up: validate the whole configuration before any job runs, and helpers.
import os
import sys
from pathlib import Path

# Parallelism comes from Snakemake jobs: keep BLAS single-threaded inside each job.
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

sys.path.insert(0, str(Path(workflow.basedir) / "src"))
LIBRARY = Path(workflow.basedir) / "src" / "wahwah"

from snakemake.exceptions import WorkflowError
from wahwah.config.configtools import ConfigError, file_setting
from wahwah.analysis.inference import check_config as check_inference_config
from wahwah.config.runconfig import validate_run_config
from wahwah.sources import dependency_files
from wahwah.scheduling import one_reevaluation_timer

one_reevaluation_timer()  # Snakemake's scheduler otherwise multiplies its wake-up timers (wahwah/scheduling.py)



def configfiles_by_precedence():
    """Config files, lowest precedence first: `configfile:` then --configfile files."""
    cli = [str(f) for f in workflow.overwrite_configfiles]
    files = [str(f) for f in workflow.configfiles if str(f) not in cli] + cli
    here = Path.cwd()
    return [str(Path(f).relative_to(here)) if Path(f).is_relative_to(here) else f for f in files]


# `model: calibrated` runs every stage on the inference stage's posterior-mean device file (from an
# earlier run of the default model); the inference stage itself always fits the supplement's model.
CALIBRATED_DEVICE = "results/inference/calibrated_device.yaml"
SUPPLEMENT_DEVICE = {"device": config.get("device"), "device_overrides": config.get("device_overrides", {})}
if config.get("model") == "calibrated":
    if not Path(CALIBRATED_DEVICE).is_file():
        where = file_setting(["model"], configfiles_by_precedence(), "config/config.yaml")
        raise WorkflowError(f"invalid configuration: {where}: key 'model': 'calibrated' needs {CALIBRATED_DEVICE}, "
                            "the inference stage's output; build it first with the default model "
                            "(snakemake --cores 2 results/tables/inference.csv); allowed: supplement, calibrated")
    config["device"], config["device_overrides"] = CALIBRATED_DEVICE, {}

try:
    RUN, DEVICE_RAW = validate_run_config(config, configfiles_by_precedence())
    if RUN["inference"]["enabled"]:
        check_inference_config(RUN, configfiles_by_precedence())
except ConfigError as exc:
    raise WorkflowError(f"invalid configuration: {exc}") from None
config.update(RUN)

BIAS_POINTS = RUN["bias_points"]
THETA_FILES = {"pi": "pi", "pi2": "pi/2"}  # file-name wildcard -> theta
ALL_TARGETS = []  # each stage adds what `rule all` builds
SCORECARD_PARTS = []  # each stage adds its scorecard rows (tidy CSV)


def pulses_for_bias(bias):
    """Pulse settings with only the Table S3 rows of one bias point (a narrow rerun trigger)."""
    rows = [r for r in RUN["pulses"]["table"] if r["bias_point"] == int(bias)]
    return {**RUN["pulses"], "table": rows}


def src(*modules):
    """Library files the rule's code depends on: the named modules ('physics/engine') and,
    transitively, everything they import, so code edits rerun exactly what they affect."""
    try:
        files = dependency_files(*modules, root=LIBRARY)
    except FileNotFoundError as exc:
        raise WorkflowError(f"src(): {exc}") from None
    return [str(f.relative_to(Path.cwd())) if f.is_relative_to(Path.cwd()) else str(f) for f in files]


localrules:
    all,


wildcard_constraints:
    bias=r"\d+",
    theta="pi|pi2",
