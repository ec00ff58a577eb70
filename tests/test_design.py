"""The design procedure as one library call (wahwah.control.design.design): the same optimum whether it
computes the landscape itself (`wahwah design`) or takes the landscape rule's grid (landscape_optimum), Table
S3's pulse found in the config, and the robust variant no worse than the nominal optimum in the worst case."""

from pathlib import Path

import numpy as np
import pytest
import yaml

from wahwah.control.design import design, paper_pulse
from wahwah.control.landscape import grid_axes, landscape, make_panel
from wahwah.physics.device import load_device

ROOT = Path(__file__).resolve().parents[1]
CONFIG = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
LAND = {**CONFIG["landscape"], "n_Am": 9, "n_fm": 9, "n_phases": 24, "optimiser_starts": 1, "optimiser_max_evals": 40}
DEVICE = load_device(ROOT / "config/devices/vesterinen2014.yaml", 1)


def test_table_s3_row_is_found_by_bias_point_tg_and_theta():
    row = paper_pulse(CONFIG["pulses"], 1, 16, "pi")
    assert row is not None and row["envelope"] == "wahwah" and row["target"] == "qa" and row["tg_ns"] == 16
    assert paper_pulse(CONFIG["pulses"], 1, 17.0, "pi") is None
    assert paper_pulse({**CONFIG["pulses"], "table": []}, 1, 16, "pi") is None


@pytest.fixture(scope="module")
def robust_design():
    optimal = {**CONFIG["optimal"], "robust_MHz": 2.0, "robust_points": 3}
    return design(DEVICE, 16.0, "pi", CONFIG["pulses"], CONFIG["numerics"], LAND, optimal)


def test_given_grid_gives_the_same_optimum_as_computing_it(robust_design):
    """The workflow's path (grid from the landscape rule) and the command's (grid computed) agree exactly."""
    d = robust_design
    Am, fm = grid_axes(LAND)
    panel = make_panel(DEVICE, 16.0, "pi", CONFIG["pulses"], CONFIG["numerics"], LAND)
    given = design(DEVICE, 16.0, "pi", CONFIG["pulses"], CONFIG["numerics"], LAND,
                   grid=(Am, fm, landscape(panel, Am, fm)))
    assert given.seconds["landscape"] == 0.0 and given.robust is None and given.optimal is None
    assert given.row.keys() == d.row.keys()
    for k, v in d.row.items():
        assert (v == given.row[k]) or (isinstance(v, float) and np.isnan(v) and np.isnan(given.row[k])), k
    assert d.keys == {"bias_point": 1, "tg_ns": 16.0, "theta": "pi"}


def test_optimum_beats_drag_and_table_s3_below_the_speed_limit(robust_design):
    """t_g = 16 ns < 2pi/|delta| = 17.5 ns: DRAG leaks, the optimum leaks far less, under Table S3's gate error."""
    row = robust_design.row
    assert np.isfinite(row["Am_paper"]) and robust_design.paper is not None  # Table S3 lists this pulse
    assert row["max_P2b_drag"] > 0.1 and row["max_P2b_opt"] < 1e-3 * row["max_P2b_drag"]
    assert row["max_P2b_opt"] <= row["max_P2b_paper"] and row["gate_error_opt"] <= row["gate_error_cap"]


def test_robust_pulse_has_the_smaller_worst_case(robust_design):
    q = robust_design.robust_quality
    assert list(robust_design.robust_offsets_MHz) == [-2.0, 0.0, 2.0]
    assert q["robust"]["worst_P2b"] <= q["Wah-Wah"]["worst_P2b"] * (1 + 1e-9)
    nominal = q["Wah-Wah"]
    assert nominal["max_P2b"] <= nominal["worst_P2b"] and nominal["worst_P2b"] > 10 * nominal["max_P2b"]


def test_bad_family_is_refused():
    with pytest.raises(ValueError, match="family"):
        design(DEVICE, 16.0, "pi", CONFIG["pulses"], CONFIG["numerics"], LAND, family="drag")
    with pytest.raises(ValueError, match="optimal settings"):
        design(DEVICE, 16.0, "pi", CONFIG["pulses"], CONFIG["numerics"], LAND, family="optimal")
