"""The decoherence stage in the workflow: config checks, DAG, scorecard rows (issue 4, sections 2, 5)."""

import subprocess
import sys

import pandas as pd
import pytest
import yaml

from wahwah.config.configtools import ConfigError
from wahwah.config.runconfig import validate_run_config
from wahwah.report.scorecard import decoherence_scorecard

from conftest import ROOT


def base_config():
    return yaml.safe_load((ROOT / "config" / "config.yaml").read_text())


def test_decoherence_defaults_and_cross_checks(monkeypatch):
    monkeypatch.chdir(ROOT)
    cfg = base_config()
    cfg.pop("decoherence")
    filled, _ = validate_run_config(cfg, ["config/config.yaml"])
    assert filled["decoherence"]["virtual_z"]["qb_drive_coupling_to_qa"] == "derived"
    assert filled["decoherence"]["virtual_z"]["optima_table"] is None
    bad = base_config()
    bad["decoherence"]["tg_ns"] = 18
    with pytest.raises(ConfigError, match="decoherence.tg_ns"):
        validate_run_config(bad, ["config/config.yaml"])
    bad = base_config()
    bad["decoherence"]["virtual_z"]["qb_drive_coupling_to_qa"] = "guess"
    with pytest.raises(ConfigError, match="qb_drive_coupling_to_qa"):
        validate_run_config(bad, ["config/config.yaml"])


def test_smoke_dag_contains_the_stage():
    out = subprocess.run([sys.executable, "-m", "snakemake", "-n", "--cores", "1", "--forceall",
                          "--configfile", "tests/config/smoke.yaml"], cwd=ROOT, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr[-2000:]
    for rule in ("superops", "coherence", "virtual_z", "idling", "fig_decoherence", "scorecard_decoherence"):
        assert rule in out.stdout


def test_scorecard_rows():
    t2 = pd.DataFrame([{"transmon": "qb", "T2_ramsey_us": 0.63, "T2_echo_us": 1.38, "T2_ramsey_table_us": 0.64,
                        "T2_echo_table_us": 1.4}])
    vz = pd.DataFrame([{"spectator": "qb", "driven": "qa", "envelope": "wahwah", "theta": "pi", "parameters": "paper",
                        "phase_deg_per_pulse": -40.0, "paper_deg_per_pulse": 38.0},
                       {"spectator": "qb", "driven": "qa", "envelope": "drag", "theta": "pi", "parameters": "paper",
                        "phase_deg_per_pulse": 54.0, "paper_deg_per_pulse": float("nan")}])
    rows = decoherence_scorecard(t2, vz, {"used": 1.36, "choice": "fitted"}).set_index("quantity")
    assert rows.loc["T2 Ramsey Qb", "simulated_value"] == 0.63
    assert rows.loc["Qb phase per Qa Wah-Wah pi pulse", "simulated_value"] == 40.0
    assert len(rows) == 4
