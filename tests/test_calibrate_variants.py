"""`wahwah calibrate --extension / --discrepancy` on the example user chip (simulated from the product model,
J = 0): the bus variant with a J prior pinned at 0 is the product fit, its device file carries J, no measurement
kind needs an inflation, and a misspelt option value is refused in one line with nothing written."""

import json

import pandas as pd
import pytest
import yaml
from test_calibrate import EXAMPLE, PARAMETERS, ROOT, TRUTH  # the example chip and the fitted couplings

from wahwah.cli import main
from wahwah.config.devicefile import load_device_file
from wahwah.physics.parameters import supplement_values


@pytest.fixture(scope="module")
def variants(tmp_path_factory):
    """One call, smallest fit settings: the product fit and the bus variant with J ~ N(0, 0.001 MHz)."""
    tmp = tmp_path_factory.mktemp("variants")
    settings = tmp / "small.yaml"
    settings.write_text(yaml.safe_dump({"inference": {"fit": {"sobol_points": 8, "starts": 1, "max_nfev": 10,
                                                              "importance_draws": 4}, "predictive": {"draws": 2}}}))
    out = tmp / "out"
    # in this process (--threads 1): a fork beside the test runner's threads can deadlock
    assert main(["calibrate", str(ROOT / TRUTH["device"]), str(EXAMPLE / "user_chip.csv"), "--parameters", *PARAMETERS,
                 "--extension", "bus_coupling_MHz:1e-3:0", "--config", str(settings), "--threads", "1",
                 "--no-figures", "--out", str(out)]) == 0
    return out, {f["variant"]: f for f in json.loads((out / "variants.json").read_text())}


@pytest.fixture(scope="module")
def discrepancy_inputs(variants):
    """(problem of the example as calibrate builds it, the measurement kind of each row, the fit settings, the
    product fit's posterior): what ``wahwah calibrate --discrepancy`` hands to ``variant_fits``."""
    import argparse

    from wahwah.analysis.calibrate import problem_from_measurements
    from wahwah.cli.calibrate import settings as cli_settings

    args = argparse.Namespace(config=[], device=str(ROOT / TRUTH["device"]), measurements=[str(EXAMPLE / "user_chip.csv")],
                              hold_out=[], parameters=PARAMETERS, extension=None)
    cfg, raw, m, _, centres, _ = cli_settings(args)
    inference = {**cfg["inference"], "fit": {**cfg["inference"]["fit"], "max_nfev": 10}}
    post = json.loads((variants[0] / "posterior.json").read_text())
    return problem_from_measurements(cfg, raw, centres), {r["name"]: r["kind"] for r in m.rows}, inference, post


def test_bus_variant_pinned_at_zero_is_the_product_fit(variants):
    out, fits = variants
    post = json.loads((out / "posterior.json").read_text())
    bus = fits["bus"]
    assert bus["parameters"] == post["parameters"] + ["bus_coupling_MHz"]
    for mean, m, sd in zip(bus["mean"], post["posterior_mean"], post["posterior_sd"]):
        assert abs(mean - m) < 0.05 * sd
    assert bus["sd"][:3] == pytest.approx(post["posterior_sd"], rel=0.05)
    assert abs(bus["mean"][3]) < 3e-3  # J stays at its prior
    # an extra parameter its prior pins costs no evidence: the two log-evidences agree
    assert bus["log_evidence"] == pytest.approx(fits["calibrated"]["log_evidence"], abs=0.05)
    table = pd.read_csv(out / "variants.csv", comment="#").set_index("model")
    assert table.loc["bus", "delta_log_evidence"] == pytest.approx(0, abs=0.05)


def test_bus_variant_device_file_loads_and_carries_j(variants):
    out, fits = variants
    bus = fits["bus"]
    device = load_device_file(out / "crowded30_calibrated_bus.yaml")
    assert supplement_values(device, bus["parameters"]) == pytest.approx(dict(zip(bus["parameters"], bus["mean"])))
    assert "bus_coupling_MHz" in yaml.safe_load((out / "crowded30_calibrated_bus.yaml").read_text())["extensions"]
    # the product model's file keeps the device's J (none)
    assert supplement_values(load_device_file(out / "crowded30_calibrated.yaml"), ["bus_coupling_MHz"]) == \
        {"bus_coupling_MHz": 0.0}


def test_no_measurement_kind_of_the_synthetic_chip_needs_inflation(discrepancy_inputs):
    from wahwah.analysis.calibrate import variant_fits
    from wahwah.cli.calibrate import variant_lines

    problem, kinds, inference, post = discrepancy_inputs
    fits = variant_fits(problem, post, inference, (), kinds, log=lambda s: None)
    assert [f["variant"] for f in fits] == ["calibrated", "discrepancy"]
    inflation = fits[1]["inflation"]
    assert set(inflation) == {"strobe", "phase", "beta", "leakage"}
    for kind, v in inflation.items():  # the example is simulated from the model: s = 1 within its sd
        assert v["s"] >= 1.0 and abs(v["log_s"]) <= v["log_s_sd"], (kind, v)
    lines = [line for line in variant_lines(fits) if " s = " in line]
    assert len(lines) == 4 and all(line.endswith("consistent with 1") for line in lines)


def test_an_inflated_kind_is_found(discrepancy_inputs):
    """The discrepancy fit can fail: with the strobe rows' uncertainties quoted 5x too small (chi2 ~ 25 per row at
    the product optimum), the strobe kind needs s ~ 4 and the others none."""
    import dataclasses

    import numpy as np

    from wahwah.analysis.calibrate import variant_fits
    from wahwah.cli.calibrate import variant_lines

    problem, kinds, inference, post = discrepancy_inputs
    strobe = np.array([kinds[n] == "strobe" for n in problem.observations])
    tight = dataclasses.replace(problem, sigma=np.where(strobe, problem.sigma / 5, problem.sigma))
    fits = variant_fits(tight, post, inference, (), kinds, log=lambda s: None)
    disc = fits[1]["inflation"]
    assert disc["strobe"]["log_s"] > 2 * disc["strobe"]["log_s_sd"] and 2 < disc["strobe"]["s"] < 8, disc
    for kind in ("phase", "beta", "leakage"):
        assert abs(disc[kind]["log_s"]) <= disc[kind]["log_s_sd"], (kind, disc)
    assert [line.split()[0] for line in variant_lines(fits) if line.endswith("the model misses this kind")] == ["strobe"]


@pytest.mark.parametrize("option", [["--extension", "bus:4"], ["--extension", "bus_coupling_MHz:-1"],
                                    ["--extension", "lambda2_b:0.3"], ["--parameters", "bus_coupling_MHz:4"]])
def test_a_bad_option_value_is_refused_in_one_line(option, tmp_path, capsys):
    out = tmp_path / "out"
    args = ["calibrate", str(ROOT / TRUTH["device"]), str(EXAMPLE / "user_chip.csv"), "--out", str(out)]
    if option[0] == "--extension":
        args += ["--parameters", *PARAMETERS]
    assert main(args + option) == 1
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and option[0] in err and option[1] in err, err
    if option[0] == "--parameters":  # the bus J points to the option that fits it
        assert "--extension bus_coupling_MHz:WIDTH[:CENTRE]" in err
    assert not out.exists()


def test_help_lists_the_variants(capsys):
    with pytest.raises(SystemExit):
        main(["calibrate", "--help"])
    out = capsys.readouterr().out
    assert "--extension" in out and "--discrepancy" in out
