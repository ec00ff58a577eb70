"""Pulses beyond the rotating-wave approximation (issue 20 §2): physics/lab_frame.py, experiments/beyond_rwa.py.

The propagators are checked against known physics (the Bloch-Siegert shift of a resonantly driven two-level system,
the second-order shift of a far-detuned one), against each other (lab frame against carrier frame), against the
RWA as the carrier grows, in the step and for unitarity; the comparison table on a device pulse set.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from wahwah.config.configtools import ConfigError
from wahwah.experiments.beyond_rwa import (check_config, compare_pulses, compare_trains, qubit_comparison,
                                           resolved_settings, sequence_bounds)
from wahwah.physics.device import TWO_PI, load_device
from wahwah.physics.lab_frame import bloch_siegert_coefficients, full_propagators, full_train_propagators
from wahwah.physics.model import DrivenTransmon, driven_transmon, ladder_terms
from wahwah.physics.propagate import idle, pulse_propagator, with_phase
from wahwah.physics.pulses import MHZ_PER_RAD_NS, Shape, area_amplitude

ROOT = Path(__file__).resolve().parents[1]
DEVICE = ROOT / "config" / "devices" / "vesterinen2014.yaml"


class Flat:
    """A constant unit envelope over [0, tg] (the textbook Bloch-Siegert setting)."""

    def __init__(self, tg_ns: float):
        self.tg_ns = tg_ns

    def unit_envelopes(self, t):
        return np.ones_like(t), np.zeros_like(t)


def two_level(w0: float, wc: float, lam: float = 1.0) -> DrivenTransmon:
    """A two-level system of transition w0 in the frame of a carrier wc (rad/ns)."""
    hx, hy = ladder_terms(np.array([lam]))
    return DrivenTransmon(np.diag([0.0, w0 - wc]).astype(complex), hx, hy)


def quasi_energy(w0: float, wc: float, rabi: float) -> float:
    """Splitting of the Floquet quasi-energies of a constant drive (rad/ns): one period pi/wc of the full field."""
    period = np.pi / wc
    u = full_propagators(two_level(w0, wc), Flat(period), rabi, wc, period / 400)[0]
    ev = np.linalg.eigvals(u)
    return abs(np.angle(ev[0] / ev[1])) / period


def test_two_level_bloch_siegert_shift_of_a_resonant_drive():
    """The resonance moves from w0 to w0 + b^2 / (4 w0) (Bloch and Siegert): the minimum of the quasi-energy
    splitting over the carrier; the second-order coefficients give the same shift."""
    w0, b = TWO_PI * 2.0, TWO_PI * 0.1
    detunings = np.array([-0.5, 0.0, 0.5]) * b
    eps2 = [quasi_energy(w0, w0 + d, b) ** 2 for d in detunings]
    p = np.polyfit(detunings, eps2, 2)
    shift = -p[1] / (2 * p[0])
    assert shift == pytest.approx(b**2 / (4 * w0), rel=3e-3)
    c = bloch_siegert_coefficients(two_level(w0, w0), w0)
    assert (c[1] - c[0]) * b**2 == pytest.approx(b**2 / (4 * w0), rel=1e-12)
    assert shift > 0.0  # the counter-rotating term pushes the transition up
    # the RWA has no shift: its splitting is least on resonance
    rwa = [np.ptp(np.linalg.eigvalsh(two_level(w0, w0 + d).h0 + b * two_level(w0, w0 + d).hx)) for d in detunings]
    assert np.argmin(rwa) == 1 and rwa[0] == pytest.approx(rwa[2], rel=1e-12)


def test_far_detuned_phase_is_the_integrated_shift():
    """A weak drive 400 MHz below a two-level transition: the full model's extra phase is -integral of the
    Bloch-Siegert shift lambda^2 |Omega|^2 / (2 (w0 + wc)), to the next order in Omega / detuning."""
    w0, wc = TWO_PI * 6.0, TWO_PI * 5.6
    op = two_level(w0, wc)
    shape = Shape(16.0, sigma_ns=4.0, edge_offset=True)
    amp = TWO_PI * 0.03
    u_rwa = pulse_propagator(op, shape, amp, 0.004)
    u_full = full_propagators(op, shape, amp, wc, 0.004, np.arange(4) * np.pi / 4)
    _, _, dz = qubit_comparison(u_rwa, u_full)
    c = bloch_siegert_coefficients(op, wc)
    t = np.linspace(0, 16.0, 16001)
    power = (amp * shape.unit_envelopes(t)[0]) ** 2
    predicted = -(c[1] - c[0]) * np.sum(0.5 * (power[1:] + power[:-1]) * np.diff(t))
    assert np.mean(dz) == pytest.approx(predicted, rel=0.02)
    assert abs(predicted) > 1e-4  # a shift the comparison resolves


def test_lab_frame_and_carrier_frame_agree_and_are_unitary():
    """Integrating H_lab and transforming back equals integrating the carrier-frame field; both unitary."""
    dev = load_device(DEVICE, 1)
    op = driven_transmon(dev, "qb", "qa", 4)
    wc = TWO_PI * dev.carrier_GHz("qa")
    shape = Shape(8.0, beta_ns=0.5, sigma_ns=2.0)
    phases = [0.0, 0.7, 2.1]
    rot = full_propagators(op, shape, 0.3, wc, 0.002, phases)
    lab = full_propagators(op, shape, 0.3, wc, 0.0005, phases, frame="lab")
    assert np.max(np.abs(rot - lab)) < 1e-8
    eye = np.eye(4)
    for u in (*rot, *lab):
        assert np.max(np.abs(u.conj().T @ u - eye)) < 1e-12
    assert np.max(np.abs(rot[0] - rot[1])) > 1e-4  # the carrier phase matters (counter-rotating term)
    with pytest.raises(ValueError, match="frame"):
        full_propagators(op, shape, 0.3, wc, 0.002, phases, frame="interaction")


class WithCounterRotating:
    """A shape whose unit envelopes carry the counter-rotating term (for QuTiP's solver, an independent integrator)."""

    def __init__(self, shape, carrier_rad_ns: float, chi: float):
        self.shape, self.wc, self.chi, self.tg_ns = shape, carrier_rad_ns, chi, shape.tg_ns

    def unit_envelopes(self, t):
        from wahwah.physics.lab_frame import full_quadratures

        i, q = self.shape.unit_envelopes(t)
        return full_quadratures(i, q, t, self.wc, self.chi)


def test_magnus_against_qutips_adaptive_solver():
    """The full carrier-frame propagator on 2 ps Magnus steps against QuTiP's ODE solver (tight tolerances)."""
    import qutip

    from wahwah.physics.propagate import reference_propagator

    dev = load_device(DEVICE, 1)
    op = driven_transmon(dev, "qb", "qa", 3)
    wc = TWO_PI * dev.carrier_GHz("qa")
    shape = Shape(3.0, beta_ns=0.3, sigma_ns=0.75)
    ref = reference_propagator(*(qutip.Qobj(m) for m in (op.h0, op.hx, op.hy)), WithCounterRotating(shape, wc, 0.4),
                               0.8)
    u = full_propagators(op, shape, 0.8, wc, 0.002, [0.4])[0]
    assert np.max(np.abs(u - ref)) < 1e-7
    assert np.max(np.abs(pulse_propagator(op, shape, 0.8, 0.002) - ref)) > 1e-3  # the RWA differs


def test_full_propagator_tends_to_the_rwa_as_the_carrier_grows():
    """Fixed detunings (the carrier-frame energies) and Rabi rate, carrier 2, 8, 32 GHz: the difference falls as 1/f_c."""
    dev = load_device(DEVICE, 1)
    op = driven_transmon(dev, "qa", "qa", 3)
    shape = Shape(8.0, beta_ns=0.4, sigma_ns=2.0)
    amp = area_amplitude(shape, np.pi, 1.0)
    u_rwa = pulse_propagator(op, shape, amp, 0.001)
    errors = []
    for f_c in (2.0, 8.0, 32.0):
        wc = TWO_PI * f_c
        u = full_propagators(op, shape, amp, wc, 0.05 / wc, [0.0, np.pi / 2])
        errors.append(np.max(np.abs(u - u_rwa)))
    assert errors[0] > errors[1] > errors[2]
    for hi, lo in zip(errors, errors[1:]):
        assert hi / lo == pytest.approx(4.0, rel=0.35)
    assert errors[2] < 1e-2  # ~ lambda Omega / (2 w_c): the first-order (micromotion) term


def test_convergence_in_the_step():
    """Fourth order in the step: halving 8 -> 4 -> 2 ps shrinks the error by >= 10 each time; 4 ps is below 1e-6."""
    dev = load_device(DEVICE, 1)
    op = driven_transmon(dev, "qb", "qa", 4)
    wc = TWO_PI * dev.carrier_GHz("qa")
    shape = Shape(16.0, beta_ns=0.6, sigma_ns=4.0)
    amp = area_amplitude(shape, np.pi, 1.0)
    ref = full_propagators(op, shape, amp, wc, 0.0005, [0.3])[0]
    errs = [np.max(np.abs(full_propagators(op, shape, amp, wc, dt, [0.3])[0] - ref)) for dt in (0.008, 0.004, 0.002)]
    assert errs[0] / errs[1] > 10 and errs[1] / errs[2] > 10
    assert errs[1] < 1e-6  # amplitude error at 4 ps, against full - RWA differences of 1e-4 .. 1e-2


def test_drive_phase_is_a_frame_rotation_with_a_shifted_carrier_phase():
    """Without the RWA a drive phase phi is still D(phi) U D(phi)^dagger, but of the pulse at carrier phase chi - phi
    (the counter-rotating term turns the other way); a train's pulse j starts at (j - 1)(t_g + t_b)."""
    dev = load_device(DEVICE, 1)
    op = driven_transmon(dev, "qb", "qa", 3)
    wc = TWO_PI * dev.carrier_GHz("qa")
    shape = Shape(4.0, beta_ns=0.3, sigma_ns=1.0)
    phi, chi, tb = 1.1, 0.4, 0.5
    direct = full_propagators(op, shape, 0.5, wc, 0.002, [chi], phase_rad=phi)[0]
    rotated = with_phase(full_propagators(op, shape, 0.5, wc, 0.002, [chi - phi])[0], phi)
    assert np.max(np.abs(direct - rotated)) < 1e-12
    assert np.max(np.abs(direct - with_phase(full_propagators(op, shape, 0.5, wc, 0.002, [chi])[0], phi))) > 1e-4
    train = full_train_propagators(op, shape, 0.5, wc, phi, 2, tb, 0.002, [chi])[0]
    second = full_propagators(op, shape, 0.5, wc, 0.002, [chi + wc * (shape.tg_ns + tb)], phase_rad=2 * phi)[0]
    assert np.max(np.abs(train - idle(op, tb) @ second @ idle(op, tb) @ direct)) < 1e-12


def gates_table(dev, tg: float = 16.0) -> pd.DataFrame:
    """A gates table of the RB pulses at tg (area amplitudes, not calibrated: enough for the comparison)."""
    rows = []
    for target, envelope, params, am, fm, beta in (("qa", "drag", "calibrated", 0, 0, 0.6),
                                                    ("qa", "drag", "paper", 0, 0, 0.6),
                                                    ("qb", "drag", "calibrated", 0, 0, 0.7),
                                                    ("qa", "wahwah", "paper", 0.9, 12.5, 0.9)):
        for theta, angle in (("pi", np.pi), ("pi/2", np.pi / 2)):
            shape = Shape(tg, am, fm, beta, sigma_ns=tg / 4)
            amp = area_amplitude(shape, angle, dev.lambdas(target, target, 4)[0])
            rows.append({"tg_ns": tg, "target": target, "envelope": envelope, "theta": theta, "parameters": params,
                         "Am": am, "fm_MHz": fm, "beta_ns": beta, "sigma_ns": tg / 4, "edge_offset": False,
                         "A_theta_MHz": amp * MHZ_PER_RAD_NS})
    return pd.DataFrame(rows)


def test_comparison_table_of_the_rb_pulses():
    """One row per pulse, transmon and quantity; RWA and full close; the spectator's phase change is the Bloch-Siegert
    prediction within 20 %; checks converged; the Fig. 2 trains likewise (none at another bias point); the sequence
    bounds follow from the rows."""
    import yaml

    from wahwah.config.runconfig import validate_run_config

    cfg, _ = validate_run_config(yaml.safe_load((ROOT / "config" / "config.yaml").read_text()),
                                 [str(ROOT / "config" / "config.yaml")])
    cfg["beyond_rwa"].update(gate_times_ns=[16], dt_ps=8.0, check_dt_ps=16.0, carrier_phases=2)
    settings = resolved_settings(cfg)
    assert settings["levels"] == cfg["numerics"]["levels"] and settings["bias_point"] == cfg["rb"]["bias_point"]
    dev = load_device(DEVICE, settings["bias_point"])
    table = compare_pulses(dev, gates_table(dev), settings, log=lambda _: None)
    assert len(table) == 6 * 2 * 8
    assert not table.duplicated(["pulse", "transmon", "quantity"]).any()
    leak = table[table.quantity.isin(["P2_from_0", "P2_from_1"])]
    assert np.all(np.abs(leak.difference) <= 0.01 * leak.rwa + 1e-5)  # within 1 % (or 1e-5) of the RWA
    assert table[table.quantity == "process_infidelity_after_z"].full.max() < 1e-4
    assert table[table.quantity.str.startswith("P2")].step_change.max() < 1e-6
    spect = table[(table.transmon == "qb") & (table.carrier == "qa")].set_index(["pulse", "quantity"]).difference
    for pulse in ("qa_drag_pi_tg16", "qa_wahwah_pi_tg16"):
        assert spect[(pulse, "phase_deg")] == pytest.approx(spect[(pulse, "phase_bs_predicted_deg")], rel=0.2)
    trains = compare_trains(dev, gates_table(dev), settings, log=lambda _: None)
    assert len(trains) == 4 * 2 * 3 and set(trains.kind) == {"train"}
    qb = trains[(trains.transmon == "qb") & (trains.quantity == "train_P2_from_1")]
    assert np.all(np.abs(qb.difference) <= 0.02 * qb.rwa + 1e-5)
    assert trains.step_change.max() < 1e-5  # 8 ps against 16 ps (the default 4 ps against 2 ps: < 1e-7)
    settings_b2 = {**settings, "strobe": {**settings["strobe"], "bias_point": 2}}
    assert compare_trains(dev, gates_table(dev), settings_b2, log=lambda _: None).empty
    bounds = sequence_bounds(table, settings)
    assert set(bounds.quantity) == {"leakage_change_per_sequence", "eps_change_bound", "pulses_per_sequence"}
    n = bounds[(bounds.quantity == "pulses_per_sequence") & (bounds.envelope == "drag")].difference.iloc[0]
    assert n == 2 * ((4000 / 36 - 1) // 2) + 1


@pytest.mark.parametrize("override, key", [
    ({"gate_times_ns": [18.0]}, "beyond_rwa.gate_times_ns[0]"),
    ({"check_dt_ps": 4.0}, "beyond_rwa.check_dt_ps"),
    ({"check_levels": 4}, "beyond_rwa.check_levels"),
])
def test_bad_settings_name_the_file_and_key(tmp_path, override, key):
    import yaml

    from wahwah.config.runconfig import validate_run_config

    extra = tmp_path / "bad.yaml"
    extra.write_text(yaml.safe_dump({"beyond_rwa": override}))
    files = [str(ROOT / "config" / "config.yaml"), str(extra)]
    raw = yaml.safe_load(Path(files[0]).read_text())
    raw["beyond_rwa"] = override
    cfg, _ = validate_run_config(raw, files)
    with pytest.raises(ConfigError, match=re.escape(f"{extra.name}: key '{key}'")):
        check_config(cfg, files)
