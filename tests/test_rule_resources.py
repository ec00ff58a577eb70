"""Every rule that a cluster runs declares what it needs: threads, memory and run time.

The SLURM profile (profiles/slurm) sets no default allocation, so a rule without them would be
submitted with the cluster's defaults. Local rules (declared with `localrules:`) run in the
Snakemake process's host, never through sbatch, and are left out. Parsed from the workflow's
files, not by running Snakemake (milliseconds).
"""

import sys

import pytest
import yaml

from conftest import ROOT

sys.path.insert(0, str(ROOT / "tests" / "cluster"))
from workflow_rules import workflow_rules  # noqa: E402

RULES = workflow_rules(ROOT)
CLUSTER_RULES = sorted(name for name, rule in RULES.items() if not rule.local)
NODE_CPUS, NODE_MEM_MB = 2, 16000  # the smallest machine the README's commands are for


def test_the_parser_sees_the_workflow():
    assert {"landscape", "rb_simulate", "inference_fit", "chip_simultaneous_rb"} <= set(CLUSTER_RULES)
    assert {"all", "fig1", "report_figure"} <= {name for name, rule in RULES.items() if rule.local}
    assert RULES["inference_fit"].threads == "2"


@pytest.mark.parametrize("name", CLUSTER_RULES)
def test_rule_declares_threads_memory_and_runtime(name):
    rule = RULES[name]
    assert rule.threads is not None, f"{rule.file}: rule {name} has no threads:"
    for key in ("mem_mb", "runtime"):
        assert key in rule.resources, f"{rule.file}: rule {name} has no resources: {key}="
    threads, mem_mb, runtime = (int(v) for v in (rule.threads, rule.resources["mem_mb"], rule.resources["runtime"]))
    assert 1 <= threads <= NODE_CPUS, f"{rule.file}: rule {name}: threads {threads}"
    assert 100 <= mem_mb <= NODE_MEM_MB, f"{rule.file}: rule {name}: mem_mb {mem_mb}"
    assert 1 <= runtime <= 24 * 60, f"{rule.file}: rule {name}: runtime {runtime} min"


def test_slurm_profile_sets_no_blanket_allocation():
    profile = yaml.safe_load((ROOT / "profiles" / "slurm" / "config.yaml").read_text())
    blanket = {"mem_mb", "mem", "runtime", "cpus_per_task", "threads"} & set(profile.get("default-resources", {}))
    assert not blanket, f"profiles/slurm/config.yaml: default-resources sets {sorted(blanket)}; the rules declare them"
    assert not profile.get("set-threads") and not profile.get("set-resources")


# targets without a job of their own, and the speed-limit map (its own target, built by tests/test_speed_map.py)
NOT_IN_SMOKE = {"adequacy", "beyond", "chip", "protocol", "speed_limit_map", "speed_map_chunk", "speed_map_table",
                "fig_speed_limit_map"}


def test_the_smoke_config_runs_every_rule(tmp_path):
    """CI's smoke workflow exercises every rule of the workflow but the targets above (a dry run from nothing)."""
    import re
    import subprocess

    from smoke import SMOKE, copy_workflow

    work = copy_workflow(tmp_path)
    out = subprocess.run([sys.executable, "-m", "snakemake", "-n", "--cores", "2", "--configfile", SMOKE],
                         cwd=work, capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]
    ran = set(re.findall(r"^(?:local)?rule (\w+):", out.stdout, flags=re.M))
    assert sorted(set(RULES) - ran - NOT_IN_SMOKE) == []
