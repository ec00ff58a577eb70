"""The `wahwah` console command: help texts, config checks, device summaries and Wah-Wah design."""

import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from wahwah.cli import main

ROOT = Path(__file__).resolve().parents[1]
PAPER = "config/devices/vesterinen2014.yaml"
CROWDED = "config/devices/crowded30.yaml"

# Columns of results/tables/wahwah_optima.csv (control.optima.optimum_row), which the
# virtual-Z and RB stages read.
OPTIMA_COLUMNS = [
    "bias_point", "tg_ns", "theta", "max_P2b_drag", "gate_error_drag", "beta_ns_drag", "Am_opt", "fm_MHz_opt",
    "beta_ns_opt", "A_theta_MHz_opt", "max_P2b_opt", "gate_error_opt", "internal_leakage_opt", "gate_error_cap",
    "Am_paper", "fm_MHz_paper", "beta_ns_paper", "A_theta_MHz_paper", "max_P2b_paper", "gate_error_paper",
    "valid_paper", "beta_ns_paper_cal", "max_P2b_paper_cal", "gate_error_paper_cal", "Am_local", "fm_MHz_local",
    "beta_ns_local", "max_P2b_local", "gate_error_local",
]


@pytest.fixture(autouse=True)
def at_root(monkeypatch):
    """Relative paths (the config's device) resolve as in the workflow: from the repository root."""
    monkeypatch.chdir(ROOT)


@pytest.mark.parametrize("command", [[], ["design"], ["check"], ["device"], ["speed-limit"]],
                         ids=["wahwah", "design", "check", "device", "speed-limit"])
def test_help_of_every_subcommand(command, capsys):
    with pytest.raises(SystemExit) as exc:
        main([*command, "--help"])
    assert exc.value.code == 0
    out = capsys.readouterr().out
    assert out.startswith("usage: wahwah") and "--help" in out


def test_check_accepts_the_default_and_the_crowded_config(capsys):
    assert main(["check", "config/config.yaml"]) == 0
    assert capsys.readouterr().out.strip() == "OK: vesterinen2014, bias points 1, 2, 3, gate times 16, 20, 24 ns"
    assert main(["check", "config/config.yaml", "config/crowded30.yaml"]) == 0
    assert capsys.readouterr().out.startswith("OK: crowded30, bias points 1,")


def test_check_rejects_a_bad_config_naming_file_and_key(tmp_path, capsys):
    bad = tmp_path / "user.yaml"
    bad.write_text(yaml.safe_dump({"numerics": {"dt_ns": 0}}))
    assert main(["check", "config/config.yaml", str(bad)]) == 1
    err = capsys.readouterr().err
    assert err.startswith("invalid configuration: ") and f"{bad}: key 'numerics.dt_ns'" in err and "must be > 0" in err
    # a later file's list replaces the earlier one (deep merge as snakemake --configfile)
    bias = tmp_path / "bias.yaml"
    bias.write_text(yaml.safe_dump({"bias_points": [3]}))
    assert main(["check", "config/config.yaml", "config/crowded30.yaml", str(bias)]) == 1
    assert f"{bias}: key 'bias_points[0]'" in capsys.readouterr().err


def test_console_script_exit_status(tmp_path):
    exe = shutil.which("wahwah", path=str(Path(sys.executable).parent))
    if exe is None:
        pytest.skip("console script not installed (pip install -e .)")
    bad = tmp_path / "user.yaml"
    bad.write_text(yaml.safe_dump({"gate_times_ns": [-16]}))
    run = subprocess.run([exe, "check", "config/config.yaml", str(bad)], cwd=ROOT, capture_output=True, text=True)
    assert run.returncode == 1 and "key 'gate_times_ns[0]'" in run.stderr and not run.stdout


def delta_MHz(text: str) -> list[float]:
    return [float(v) for v in re.findall(r"delta/2pi = f12_b - f01_a = ([+-][\d.]+) MHz", text)]


def test_device_prints_delta_and_speed_limit(capsys):
    assert main(["device", PAPER, "--bias-point", "1"]) == 0
    out = capsys.readouterr().out
    assert delta_MHz(out) == [57.0] and "2pi/|delta| = 17.54 ns" in out
    assert "qa: (1, 2.4), qb: (0.5, 1.2)" in out  # Table S-couplings of the omega_01^a drive
    assert main(["device", CROWDED]) == 0
    deltas = delta_MHz(capsys.readouterr().out)
    assert len(deltas) == 2 and abs(abs(deltas[0]) - 30.0) < 3.0  # bias point 1: |delta|/2pi ~ 30 MHz
    assert main(["device", PAPER, "--bias-point", "7"]) == 1
    assert "allowed: [1, 2, 3]" in capsys.readouterr().err


def test_design_beats_drag_below_the_speed_limit(tmp_path, capsys):
    """t_g = 16 ns < 2pi/|delta| = 17.5 ns: DRAG leaks, the optimised Wah-Wah pulse does not."""
    fast = tmp_path / "fast.yaml"  # a small optimiser budget; everything else the schema defaults
    fast.write_text(yaml.safe_dump({"landscape": {"optimiser_starts": 1, "optimiser_max_evals": 40}}))
    out_csv = tmp_path / "optimum.csv"
    assert main(["design", PAPER, "--bias-point", "1", "--tg", "16", "--theta", "pi", "--grid", "9",
                 "--config", str(fast), "--csv", str(out_csv)]) == 0
    printed = capsys.readouterr().out
    assert "Wah-Wah" in printed and "DRAG" in printed and "200 phases" in printed
    table = pd.read_csv(out_csv)
    assert list(table.columns) == OPTIMA_COLUMNS and len(table) == 1
    row = table.iloc[0]
    assert (row.bias_point, row.tg_ns, row.theta) == (1, 16.0, "pi")
    assert row.max_P2b_drag > 0.1  # DRAG at 16 ns: a large part of |1_b> ends in |2_b>
    assert row.max_P2b_opt < 1e-3 * row.max_P2b_drag
    assert row.gate_error_opt <= row.gate_error_cap == 1e-2
    assert -1.0 <= row.Am_opt <= 1.0 and row.Am_opt != 0.0
    assert (tmp_path / "optimum.csv.json").is_file()


def test_design_rejects_a_grid_without_the_drag_column(capsys):
    assert main(["design", PAPER, "--bias-point", "1", "--tg", "16", "--theta", "pi", "--grid", "10"]) == 1
    assert "--grid" in capsys.readouterr().err


WAVEFORM_COLUMNS = ["bias_point", "tg_ns", "target", "envelope", "theta", "parameters", "t_ns", "I_MHz", "Q_MHz"]


@pytest.mark.parametrize("option, value, named", [
    ("--basis", "1", "--basis"), ("--basis", "17", "--basis"), ("--max-amplitude-MHz", "0", "--max-amplitude-MHz"),
    ("--max-amplitude-MHz", "-5", "--max-amplitude-MHz"), ("--tg", "16.5", "--tg"), ("--family", "wahwah", "--waveform")])
def test_design_optimal_rejects_bad_input_writing_nothing(tmp_path, capsys, option, value, named):
    """A basis below 2 or above the pulse's 16 samples, a non-positive bound, a t_g off the clock, --waveform
    without --family optimal: one line naming the option, exit 1, nothing written."""
    args = {"--tg": "16", "--family": "optimal", "--basis": None, "--max-amplitude-MHz": None, option: value}
    argv = ["design", PAPER, "--bias-point", "1", "--theta", "pi", "--waveform", str(tmp_path / "w.csv")] + \
        [x for k, v in args.items() if v for x in (k, v)]
    assert main(argv) == 1
    err = capsys.readouterr().err.strip()
    assert named in err and "\n" not in err and ("allowed" in err or "must be" in err)
    assert not any(tmp_path.iterdir())


def test_design_optimal_exports_the_played_pulse(tmp_path, capsys):
    """A reduced optimal design: the waveform columns, envelope 'optimal', and its quoted numbers recomputed from
    the exported samples, zero-order held at the clock, beat DRAG's."""
    from wahwah.control.landscape import make_panel
    from wahwah.control.optimal import quality
    from wahwah.physics.device import load_device
    from wahwah.physics.pulses import HeldSamples

    fast = tmp_path / "fast.yaml"
    fast.write_text(yaml.safe_dump({"landscape": {"optimiser_starts": 1, "optimiser_max_evals": 40, "n_phases": 40},
                                    "optimal": {"random_starts": 0, "max_iterations": 60}}))
    out = tmp_path / "optimal.csv"
    assert main(["design", PAPER, "--bias-point", "1", "--tg", "16", "--theta", "pi", "--grid", "9", "--config",
                 str(fast), "--family", "optimal", "--basis", "6", "--max-amplitude-MHz", "60",
                 "--waveform", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "as played (zero-order hold at 1 GS/s)" in printed and "optimal" in printed
    wave = pd.read_csv(out)
    assert list(wave.columns) == WAVEFORM_COLUMNS and len(wave) == 16
    assert set(wave.envelope) == {"optimal"} and set(wave.target) == {"qa"} and set(wave.theta) == {"pi"}
    meta = json.loads((tmp_path / "optimal.csv.json").read_text())["parameters"]
    cfg = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())  # = the schema defaults the command used
    pan = make_panel(load_device(PAPER, 1), 16.0, "pi", cfg["pulses"], cfg["numerics"],
                     {**cfg["landscape"], "n_phases": 40})
    q = quality(pan, HeldSamples.from_waveform(wave, 1.0), 1.0, 1.0)  # the AWG: sample k held over [k, k + 1) ns
    assert q["max_P2b"] == pytest.approx(meta["max_P2b"], rel=1e-6)
    assert q["gate_error"] == pytest.approx(meta["gate_error"], rel=1e-6)
    assert meta["peak_MHz"] == pytest.approx(np.max(np.hypot(wave.I_MHz, wave.Q_MHz)), rel=1e-9)
    assert meta["peak_MHz"] <= 60 * 1.01 and meta["max_P2b"] < 1e-3 and meta["gate_error"] < 1e-3
