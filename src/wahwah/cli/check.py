"""``wahwah check``: validate run config files (and their device) exactly as workflow/rules/common.smk does."""

from __future__ import annotations

from wahwah.analysis.inference import check_config as check_inference_config
from wahwah.cli.common import read_merged, refuse
from wahwah.config.configtools import ConfigError
from wahwah.config.runconfig import validate_run_config


def run(args) -> int:
    """Validate run config files (and their device) exactly as workflow/rules/common.smk does."""
    try:
        run, device = validate_run_config(read_merged(args.configs), args.configs)
        if run["inference"]["enabled"]:
            check_inference_config(run, args.configs)
    except ConfigError as exc:
        return refuse(exc)
    times = ", ".join(f"{float(t):g}" for t in run["gate_times_ns"])
    print(f"OK: {device['name']}, bias points {', '.join(map(str, run['bias_points']))}, gate times {times} ns")
    return 0


def add_parser(sub) -> None:
    p = sub.add_parser(
        "check",
        help="validate run config files and their device file as the workflow does; runs nothing",
        description="Deep-merge the files in order (as snakemake --configfile does: mappings merge, lists are "
                    "replaced), then validate them and the device file they name with the workflow's checks. "
                    "Prints OK or the error naming file and key (exit status 1). Nothing is run or written.")
    p.add_argument("configs", nargs="+", metavar="CONFIG.yaml",
                   help="run config files, lowest precedence first (typically config/config.yaml first)")
    p.set_defaults(func=run)
