"""`wahwah calibrate` on the example user chip (crowded30 with perturbed couplings): the fit recovers the
couplings that made the data within its intervals, a held-out row is predicted, bad input writes nothing."""

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from wahwah.cli import main
from wahwah.config.devicefile import load_device_file
from wahwah.physics.parameters import supplement_values

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "config" / "measurements" / "examples"
TRUTH = yaml.safe_load((EXAMPLE / "user_chip_truth.yaml").read_text())
PARAMETERS = ["lambda1_b:0.1", "lambda2_b:0.3", "lambda2_a:0.5"]


@pytest.fixture(scope="module")
def calibrated(tmp_path_factory):
    """The example, reduced fit settings (one local fit, 8 importance draws); one row marked held out."""
    tmp = tmp_path_factory.mktemp("calibrate")
    lines = (EXAMPLE / "user_chip.csv").read_text().splitlines()
    rows = [lines[0], lines[1] + ",role"] + [l + (",held_out" if l.startswith("phase,qb,qa,drag,pi,") else ",")
                                             for l in lines[2:]]
    data = tmp / "chip.csv"
    data.write_text("\n".join(rows) + "\n")
    data.with_suffix(".yaml").write_text((EXAMPLE / "user_chip.yaml").read_text())
    settings = tmp / "reduced.yaml"
    settings.write_text(yaml.safe_dump({"inference": {"fit": {"sobol_points": 16, "starts": 1, "max_nfev": 15,
                                                              "importance_draws": 8}, "predictive": {"draws": 3},
                                                "profile": {"points": 3, "max_nfev": 2}}}))
    out = tmp / "out"
    # one process: the test runner has threads, and a fork beside them can deadlock
    assert main(["calibrate", TRUTH["device"], str(data), "--parameters", *PARAMETERS, "--out", str(out),
                 "--config", str(settings), "--threads", "1"]) == 0
    return out


def test_calibrate_recovers_the_couplings_that_made_the_measurements(calibrated, monkeypatch):
    monkeypatch.chdir(ROOT)
    post = json.loads((calibrated / "posterior.json").read_text())
    truth = TRUTH["truth"]
    design = supplement_values(load_device_file(TRUTH["device"]), truth)
    for name, mean, sd in zip(post["parameters"], post["posterior_mean"], post["posterior_sd"]):
        assert abs(mean - truth[name]) < 2 * sd, (name, mean, sd, truth[name])  # within the 95 % interval
        assert abs(mean - truth[name]) < abs(design[name] - truth[name])  # closer than the prior centre
    # lambda2_b (the omega_01^a drive on Q_b's 1-2 transition, 30 MHz from the carrier) is pinned hardest
    assert post["posterior_sd"][1] < 0.1 * post["prior_width"][1]
    assert post["chi2_observations"] < 2 * post["n_observations"]
    for name in ("inference", "predictions"):  # the stage's two figures, each beside its data
        assert (calibrated / f"{name}.png").stat().st_size > 0 and (calibrated / f"{name}_figure.csv").is_file()
    profile = pd.read_csv(calibrated / "profile.csv")
    assert profile.delta_cost.min() == pytest.approx(0, abs=1e-6) and profile.delta_cost.max() > 1
    device = load_device_file(calibrated / "crowded30_calibrated.yaml")
    assert supplement_values(device, truth) == pytest.approx(dict(zip(post["parameters"], post["posterior_mean"])))


def test_a_held_out_row_is_predicted_never_fitted(calibrated):
    post = json.loads((calibrated / "posterior.json").read_text())
    assert "phase_qa_drag_pi_deg" not in [o["name"] for o in post["observations"]]
    table = pd.read_csv(calibrated / "predictions.csv")
    held = table[table.role == "held_out"].set_index("quantity")
    assert list(held.index) == ["phase_qa_drag_pi_deg"]
    # the Q_b drive's cross-coupling is not fitted: the prediction is the device file's 5.86 deg, 0.2 sd off
    assert held.loc["phase_qa_drag_pi_deg", "calibrated"] == pytest.approx(5.858, abs=0.01)
    assert abs(held.loc["phase_qa_drag_pi_deg", "pull"]) < 1
    assert np.all(table.ci68_low <= table.ci68_high)


def test_bad_input_writes_nothing(tmp_path, capsys):
    data = tmp_path / "chip.csv"
    text = (EXAMPLE / "user_chip.csv").read_text().replace("beta,qb,qb,drag,pi,1,16,,,,,,,", "beta,qc,qc,drag,pi,1,16,,,,,,,")
    data.write_text(text)
    data.with_suffix(".yaml").write_text((EXAMPLE / "user_chip.yaml").read_text())
    out = tmp_path / "out"
    assert main(["calibrate", TRUTH["device"], str(data), "--parameters", *PARAMETERS, "--out", str(out)]) == 1
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "chip.csv: row 15, column 'target'" in err and "no transmon 'qc'" in err
    assert not out.exists()
    assert main(["calibrate", TRUTH["device"], str(EXAMPLE / "user_chip.csv"), "--parameters", "lambda9:0.1",
                 "--out", str(out)]) == 1
    assert "--parameters" in capsys.readouterr().err and not out.exists()
    # the bus J is the model comparison's: the product model's observables would leave it unconstrained
    assert main(["calibrate", TRUTH["device"], str(EXAMPLE / "user_chip.csv"), "--parameters", "bus_coupling_MHz:4",
                 "--out", str(out)]) == 1
    assert "bus_coupling_MHz:4" in capsys.readouterr().err and not out.exists()
    # the paper's file gives no DRAG pi/2 strobe row: the model cannot play that train without Table S3's row
    paper = str(ROOT / "config" / "measurements" / "vesterinen2014.csv")
    assert main(["calibrate", str(ROOT / "config/devices/vesterinen2014.yaml"), paper, "--parameters", "lambda2_b:0.3",
                 "--out", str(out)]) == 1
    assert "qa drag pi/2 pulse" in capsys.readouterr().err and not out.exists()


def test_design_on_the_posterior_quotes_intervals_and_marks_the_threshold(calibrated, tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(ROOT)
    fast = tmp_path / "fast.yaml"
    fast.write_text(yaml.safe_dump({"landscape": {"optimiser_starts": 1, "optimiser_max_evals": 40}}))
    args = ["design", str(calibrated / "crowded30_calibrated.yaml"), "--bias-point", "1", "--tg", "24", "--theta", "pi",
            "--grid", "9", "--config", str(fast), "--posterior", str(calibrated / "posterior.json"), "--draws", "4"]
    capsys.readouterr()
    assert main(args) == 0
    lines = {line.split()[0]: line for line in capsys.readouterr().out.splitlines() if "[" in line and "]:" in line}
    # DRAG at 24 ns on this chip (2pi/|delta| = 33 ns) leaks whatever the draw: its whole interval is above 1e-3
    assert "DRAG" in lines and lines["DRAG"].endswith("above the threshold 0.001")
    drag_p2 = float(lines["DRAG"].split("max_phi P2b ")[1].split()[0])
    wahwah_p2 = float(lines["Wah-Wah"].split("max_phi P2b ")[1].split()[0])
    assert drag_p2 > 0.1 and wahwah_p2 < 1e-2 * drag_p2
    error = float(lines["Wah-Wah"].split("gate error ")[1].split()[0])  # the median over the draws
    assert main(args + ["--threshold", f"{error:.6e}"]) == 0  # a threshold inside the Wah-Wah pulse's interval
    out = [line for line in capsys.readouterr().out.splitlines() if line.lstrip().startswith("Wah-Wah ")]
    assert out[-1].endswith(f"CROSSES the threshold {float(f'{error:.6e}'):g}")
    # the uncalibrated device does not carry the posterior mean: refused, one line, before any design
    assert main(args[:1] + [TRUTH["device"]] + args[2:]) == 1
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "--posterior" in err and "posterior mean" in err


def test_help(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["calibrate", "--help"])
    assert exc.value.code == 0
    out = capsys.readouterr().out
    assert out.startswith("usage: wahwah calibrate") and "--hold-out" in out and "--parameters" in out


def test_the_committed_example_is_what_its_seeded_generator_writes(tmp_path, monkeypatch):
    import runpy

    monkeypatch.chdir(ROOT)
    runpy.run_path(str(EXAMPLE / "make_user_chip.py"))["main"](tmp_path)
    for name in ("user_chip.csv", "user_chip.yaml", "user_chip_truth.yaml"):
        assert (tmp_path / name).read_text() == (EXAMPLE / name).read_text(), name
