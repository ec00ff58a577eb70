"""The chip stage's collision map and multi-spectator designs: physics, bookkeeping and the `wahwah chip` command."""

from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import qutip
import yaml

from wahwah.cli import main
from wahwah.config.configtools import validate
from wahwah.control import chip
from wahwah.control.landscape import landscape, make_panel, point
from wahwah.control.optimal import Objective
from wahwah.control.speed_map import detuned
from wahwah.experiments.chip import collision_map, multi_gains, settings_of
from wahwah.physics.device import load_device
from wahwah.physics.propagate import reference_propagator
from wahwah.physics.pulses import MHZ_PER_RAD_NS, MultiShape, Shape

ROOT = Path(__file__).resolve().parents[1]
PAPER = str(ROOT / "config" / "devices" / "vesterinen2014.yaml")
EXAMPLE = str(ROOT / "config" / "devices" / "four_transmon_example.yaml")
REDUCED = {"landscape": {"n_phases": 40},
           "chip": {"collisions": {"thetas": ["pi"]},
                    "design": {"grid": {"n_Am": 5, "n_fm": 5}, "optimiser_max_evals": 15, "multi_valleys": 1,
                               "multi_starts": 1, "multi_max_evals": 30, "optimal_max_iterations": 5}}}


def run_config(extra=None) -> dict:
    cfg = {"device": PAPER, "bias_points": [1], "gate_times_ns": [16.0], "pulses": {"table": []}, "calibration": {},
           "numerics": {}, "stroboscopic": {}, **REDUCED, **(extra or {})}
    return validate(cfg, "config", "<test>")


SETTINGS = settings_of(run_config())


def drive_designs(device, drive, theta="pi"):
    s = SETTINGS
    return chip.design_drive(device, drive, theta, s["tg_ns"], s["pulses"], s["numerics"], s["probe"],
                             s["collisions"], s["design"], s["optimal"], s["rate_GSps"])


def test_multishape_with_one_modulation_is_shape():
    t = np.linspace(-1.0, 17.0, 401)
    for am, fm, beta, edge in ((0.0, 0.0, 0.4, False), (0.7, 57.0, -0.3, False), (-0.5, 23.0, 0.2, True)):
        one = Shape(16.0, am, fm, beta, sigma_ns=4.0, edge_offset=edge)
        multi = MultiShape(16.0, ((am, fm),), beta, sigma_ns=4.0, edge_offset=edge)
        for a, b in zip(one.unit_envelopes(t), multi.unit_envelopes(t)):
            np.testing.assert_array_equal(a, b)
        assert multi.area() == one.area()
    drag = MultiShape(16.0, (), 0.4).unit_envelopes(t)
    np.testing.assert_array_equal(drag[0], Shape(16.0, 0.0, 0.0, 0.4).unit_envelopes(t)[0])


def test_multishape_modulations_add_and_quadrature_is_the_derivative():
    shape = MultiShape(16.0, ((0.3, 40.0), (-0.2, 90.0)), 1.0)
    t = np.linspace(0.5, 15.5, 301)
    i, q = shape.unit_envelopes(t)
    g = Shape(16.0).unit_envelopes(t)[0]
    x = t - 8.0
    expected = g * (1 - 0.3 * np.cos(2 * np.pi * 0.04 * x) + 0.2 * np.cos(2 * np.pi * 0.09 * x))
    np.testing.assert_allclose(i, expected, rtol=1e-12, atol=1e-15)
    h = 1e-5
    numeric = (shape.unit_envelopes(t + h)[0] - shape.unit_envelopes(t - h)[0]) / (2 * h)
    np.testing.assert_allclose(q, numeric, rtol=1e-6, atol=1e-9)


def test_transitions_sit_where_the_frequency_table_puts_them():
    dev = load_device(EXAMPLE, 1)
    delta = {(d, s): {t["transition"]: t for t in chip.transitions(dev, d, s, 500.0)}
             for d in chip.drives(dev) for s in dev.names if s != d}
    assert delta["qa", "qb"]["12"]["delta_MHz"] == pytest.approx(dev.delta_MHz(), abs=1e-9)  # the paper's +57
    assert delta["qa", "qb"]["12"]["delta_MHz"] == pytest.approx(57.0, abs=1e-6)
    assert delta["qc", "qa"]["12"]["delta_MHz"] == pytest.approx(-100.0, abs=1e-6)
    assert delta["qc", "qd"]["12"]["delta_MHz"] == pytest.approx(70.0, abs=1e-6)
    assert delta["qd", "qb"]["12"]["delta_MHz"] == pytest.approx(-86.0, abs=1e-6)
    assert delta["qd", "qa"]["01"]["delta_MHz"] == pytest.approx(-143.0, abs=1e-6)
    assert delta["qc", "qd"]["12"]["speed_limit_ns"] == pytest.approx(1000 / 70.0)
    narrow = {t["transition"]: t["in_window"] for t in chip.transitions(dev, "qc", "qd", 300.0)}
    assert narrow == {"01": False, "12": True}  # 0-1 at +410 MHz, 1-2 at +70 MHz


def test_generalised_panel_defaults_to_the_paper_pair():
    dev = load_device(PAPER, 1)
    s = SETTINGS
    a = make_panel(dev, 16.0, "pi", s["pulses"], s["numerics"], s["probe"])
    b = make_panel(dev, 16.0, "pi", s["pulses"], s["numerics"], s["probe"], drive="qa", spectator="qb")
    for k in ("op_a", "op_b"):
        for m in ("h0", "hx", "hy"):
            np.testing.assert_array_equal(getattr(getattr(a, k), m), getattr(getattr(b, k), m))
    assert (a.lambda1, a.theta, a.n_phases) == (b.lambda1, b.theta, b.n_phases)
    # the other way round: Q_b drives, Q_a is the spectator under Q_b's carrier
    c = make_panel(dev, 16.0, "pi", s["pulses"], s["numerics"], s["probe"], drive="qb", spectator="qa")
    e1 = (dev.transmons["qa"].f01_GHz - dev.transmons["qb"].f01_GHz) * 2 * np.pi
    assert c.op_b.energies[1] == pytest.approx(e1, rel=1e-12)
    assert c.lambda1 == pytest.approx(dev.lambdas("qb", "qb", 4)[0])


def test_paper_pair_reproduces_the_landscape_drag_column():
    """DRAG's max_phi P2 of the spectator Q_b under drive Q_a equals the landscape's A_m = 0 column."""
    dev = load_device(PAPER, 1)
    pans = chip.panels(dev, "qa", 16.0, "pi", SETTINGS["pulses"], SETTINGS["numerics"], SETTINGS["probe"])
    drag = chip.drag_design(pans["qb"])
    grid = landscape(pans["qb"], np.array([0.0, 0.5]), np.array([20.0, 60.0]))
    n = chip.spectator_numbers(pans["qb"], drag)
    assert n["max_P2"] == pytest.approx(grid["max_P2b"][0, 0], rel=1e-9)
    assert drag.gate_error == pytest.approx(grid["gate_error"][0, 0], rel=1e-9)
    assert n["max_P2"] > 1e-2  # the paper's collision: DRAG leaks at delta = +57 MHz, t_g = 16 ns


def test_generic_calibration_equals_the_landscape_point():
    dev = load_device(PAPER, 1)
    pan = chip.panels(dev, "qa", 16.0, "pi", SETTINGS["pulses"], SETTINGS["numerics"], SETTINGS["probe"])["qb"]
    ref = point(pan, 0.4, 60.0, 1.0, 0.3)
    cal = chip.calibrate_shape(pan, MultiShape(16.0, ((0.4, 60.0),), 0.0, pan.sigma_ns, pan.edge_offset), 1.0, 0.3)
    assert cal["valid"] and ref["valid"]
    assert cal["amplitude"] * MHZ_PER_RAD_NS == pytest.approx(ref["A_theta_MHz"], rel=1e-6)
    assert cal["beta_ns"] == pytest.approx(ref["beta_ns"], rel=1e-5, abs=1e-7)
    assert cal["gate_error"] == pytest.approx(ref["gate_error"], rel=1e-4, abs=1e-12)


def test_spectator_under_a_foreign_carrier_matches_qutip():
    """Drive qc's two-modulation pulse on spectator qd (its 1-2 transition +70 MHz from qc's carrier): the fast
    propagator of the designs equals QuTiP's adaptive integration of the same Hamiltonian."""
    dev = load_device(EXAMPLE, 1)
    pan = chip.panels(dev, "qc", 16.0, "pi", SETTINGS["pulses"], SETTINGS["numerics"], SETTINGS["probe"])["qd"]
    shape = MultiShape(16.0, ((0.3, 60.0), (-0.2, 95.0)), 0.35, pan.sigma_ns, pan.edge_offset)
    design = chip.Design("wahwah_multi", ("qd", "qa"), shape, 0.2, 0.0)
    fast = chip.unitary(pan.op_b, design, 16.0, pan.dt_ns)
    op = pan.op_b
    slow = reference_propagator(qutip.Qobj(op.h0), qutip.Qobj(op.hx), qutip.Qobj(op.hy), shape, 0.2)
    np.testing.assert_allclose(fast, slow, atol=1e-7)
    assert np.abs(fast[2, 1]) ** 2 > 1e-4  # the pulse does drive the collision


def test_far_detuned_spectator_is_endangered_by_nobody():
    """Q_b's 1-2 transition 1.5 GHz above Q_a's carrier: nobody is endangered, only DRAG is made. What is left
    of P2 comes from the envelope's steps at the edges (no edge offset): it falls as 1 / delta^2."""
    far = [drive_designs(detuned(load_device(PAPER, 1), d), "qa") for d in (1500.0, 3000.0)]
    assert far[0].endangered == []
    assert [d.family for d in far[0].designs] == ["drag"]
    assert far[0].drag_P2["qb"] < SETTINGS["collisions"]["endangered_P2"]
    assert far[1].drag_P2["qb"] == pytest.approx(far[0].drag_P2["qb"] / 4, rel=0.3)


def test_multi_spectator_objective_gradient_is_exact():
    dev = load_device(EXAMPLE, 1)
    s = SETTINGS
    pans = chip.panels(dev, "qc", 16.0, "pi", s["pulses"], s["numerics"], {**s["probe"], "n_phases": 8})
    obj = Objective(pans["qd"], 3, 80.0 / MHZ_PER_RAD_NS, 1.0, 8.0, None, (0.0,), (pans["qa"],))
    one = Objective(pans["qd"], 3, 80.0 / MHZ_PER_RAD_NS, 1.0, 8.0, None)
    x = obj.project(Shape(16.0, 0.0, 0.0, 0.3), 0.12) + 0.02 * np.random.default_rng(3).standard_normal(6)
    value, grad = obj(x)
    numeric = np.array([(obj(x + 1e-6 * e)[0] - obj(x - 1e-6 * e)[0]) / 2e-6 for e in np.eye(6)])
    np.testing.assert_allclose(grad, numeric, rtol=1e-4, atol=1e-7)
    assert obj.terms(x)["max_P2b"] >= one.terms(x)["max_P2b"]  # the joint max covers Q_a's train as well


def test_multi_spectator_design_no_worse_than_worst_neighbour_wahwah():
    """Drive qc endangers qd (+70 MHz) and qa (-100 MHz): on its own objective (max over every spectator of
    max_phi P2) the multi-modulation Wah-Wah is no worse than the Wah-Wah designed for the worst neighbour."""
    dev = load_device(EXAMPLE, 1)
    dd = drive_designs(dev, "qc")
    assert dd.endangered == ["qd", "qa"]
    worst = {d.family + "+".join(d.designed_for): max(chip.spectator_numbers(p, d)["max_P2"]
                                                     for p in dd.panels.values()) for d in dd.designs}
    assert worst["wahwah_multiqd+qa"] <= worst["wahwahqd"] * (1 + 1e-9)
    assert worst["wahwahqd"] > 0.1  # designed for qd alone, it leaves qa leaking
    multi = next(d for d in dd.designs if d.family == "wahwah_multi")
    assert len(multi.pulse.modulations) == 2 and multi.gate_error <= SETTINGS["design"]["max_gate_error"]


def test_collision_table_and_gains_on_the_paper_device():
    dev = load_device(PAPER, 1)
    table, designs = collision_map(dev, SETTINGS)
    assert set(table.drive) == {"qa", "qb"} and set(table.spectator) == {"qa", "qb"}
    qa = table[(table.drive == "qa") & (table.spectator == "qb")]
    assert qa.endangered.all() and set(qa.family) >= {"drag", "wahwah", "optimal"}
    assert qa.delta_12_MHz.iloc[0] == pytest.approx(dev.delta_MHz())
    assert designs.groupby(["drive", "theta"]).recommended.sum().eq(1).all()
    assert multi_gains(designs).empty  # one spectator per drive


def write(path: Path, data: dict) -> str:
    path.write_text(yaml.safe_dump(data))
    return str(path)


def test_cli_bad_device_one_line_exit_1_nothing_written(tmp_path, capsys):
    raw = yaml.safe_load(Path(EXAMPLE).read_text())
    raw["transmons"]["qc"]["anharmonicity_GHz"] = raw["transmons"]["qc"].pop("anharmonicity_MHz")
    bad = write(tmp_path / "bad.yaml", raw)
    out = tmp_path / "out.csv"
    assert main(["chip", bad, "--tg", "16", "--csv", str(out)]) == 1
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "bad.yaml" in err and "anharmonicity" in err
    assert not out.exists()
    assert main(["chip", EXAMPLE, "--tg", "16.5", "--csv", str(out)]) == 1  # not whole samples at 1 GS/s
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "chip.tg_ns" in err and not out.exists()
    assert main(["chip", EXAMPLE, "--tg", "16", "--bias-point", "2", "--csv", str(out)]) == 1
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "--bias-point" in err and "chip.bias_point" in err and not out.exists()
    cfg = write(tmp_path / "cfg.yaml", {"chip": {"design": {"grid": {"Am_min": 0.2}}}})
    assert main(["chip", EXAMPLE, "--tg", "16", "--config", cfg, "--csv", str(out)]) == 1
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "cfg.yaml" in err and "chip.design.grid.Am_min" in err
    assert not out.exists()


def test_cli_smoke_reduced(tmp_path, capsys):
    cfg = write(tmp_path / "reduced.yaml", REDUCED)
    out = tmp_path / "collisions.csv"
    assert main(["chip", PAPER, "--tg", "16", "--config", cfg, "--csv", str(out)]) == 0
    text = capsys.readouterr().out
    assert "drive qa" in text and "endangered qb" in text and "*" in text
    assert "neighbour qb: 01 +403 MHz (2.5 ns), 12 +57 MHz (17.5 ns)" in text
    table = pd.read_csv(out)
    assert {"drive", "spectator", "design", "max_P2", "induced_phase_deg", "gate_error"} <= set(table.columns)
    assert table.recommended.any()


def test_recommendation_rule():
    scores = {"drag": 0.3, "wahwah[qb]": 1e-6, "optimal[qb]": 1e-8}
    errors = {"drag": 2e-4, "wahwah[qb]": 5e-4, "optimal[qb]": 2e-3}
    assert chip.recommend(scores, errors, 1e-3) == "wahwah[qb]"  # optimal leaks least but misses the cap
    assert chip.recommend(scores, errors, 1e-2) == "optimal[qb]"
    assert chip.recommend(scores, errors, 1e-5) == "drag"  # none meets the cap: least gate error


def test_run_config_refuses_a_design_grid_without_drag(tmp_path):
    from wahwah.config.configtools import ConfigError, deep_merge
    from wahwah.config.runconfig import validate_run_config

    base = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    bad = write(tmp_path / "bad.yaml", {"chip": {"design": {"grid": {"Am_min": 0.1}}}})
    cfg = deep_merge(base, yaml.safe_load(Path(bad).read_text()))
    with pytest.raises(ConfigError, match=r"bad\.yaml.*chip\.design\.grid\.Am_min"):
        validate_run_config(cfg, [str(ROOT / "config" / "config.yaml"), bad])


def test_spectator_error_term_gradient_is_exact_and_off_by_default():
    """The optimal objective's spectator qubit-error term (a 0-1 neighbour's error, which the train's P2 misses):
    exact gradient, equal to gates.gate_errors against the identity, and absent at weight 0."""
    dev = load_device(EXAMPLE, 1)
    s = SETTINGS
    pans = chip.panels(dev, "qa", 16.0, "pi", s["pulses"], s["numerics"], {**s["probe"], "n_phases": 8})
    args = (pans["qb"], 3, 80.0 / MHZ_PER_RAD_NS, 1.0, 8.0, None, (0.0,), (pans["qd"],))
    obj, plain = Objective(*args, spectator_error_weight=0.7), Objective(*args)
    x = obj.project(Shape(16.0, 0.0, 0.0, 0.3), 0.2) + 0.02 * np.random.default_rng(4).standard_normal(6)
    value, grad = obj(x)
    numeric = np.array([(obj(x + 1e-6 * e)[0] - obj(x - 1e-6 * e)[0]) / 2e-6 for e in np.eye(6)])
    np.testing.assert_allclose(grad, numeric, rtol=1e-4, atol=1e-7)
    t, t0 = obj.terms(x), plain.terms(x)
    design = chip.Design("optimal", ("qb",), obj.pulse(x), 1.0, t["gate_error"], None, {})
    expected = sum(chip.spectator_numbers(p, design)["spectator_error"] for p in (pans["qb"], pans["qd"]))
    assert t["spectator_error"] == pytest.approx(0.7 * expected, rel=1e-6)
    assert t0["spectator_error"] == 0.0 and t["value"] > t0["value"]
