"""Leakage landscapes: max over phi of P2b against the Wah-Wah modulation (A_m, f_m), Fig. S3.

At every grid point the Q_a pulse is calibrated (A_theta and beta, the criterion of
:func:`wahwah.gates.calibrate`), then four back-to-back Q_a pulses with phases phi, 2 phi,
3 phi, 4 phi (each followed by t_b) act on Q_b, which starts in (|0> + i|1>)/sqrt 2; the
map is the largest final P2b over ``n_phases`` values of phi in [0, 2 pi). One Q_b
propagator per point serves every phase (a drive phase is a frame rotation), and only the
Q_b state is carried through the train. Pulses are calibrated a wave of grid rows at a
time: rows from A_m = 0 outward, the two rows at equal distance from A_m = 0 in one stack
(a row is warm-started by quadratic extrapolation from the three rows nearer A_m = 0, so
it can only start once they are done); the A_m = 0 row is one pulse (f_m does nothing
there). The Newton iterations of a wave are one stack (:func:`calibrate_stack`), converged
pulses leave it.
Points without a valid pulse (no in-phase area, failed calibration, gate error above
``max_gate_error``) are invalid: NaN.

Batched propagators: :mod:`wahwah.physics.batched`; batched calibration:
:mod:`wahwah.control.batch_calibration`; the Wah-Wah optimiser on these maps:
:mod:`wahwah.control.optimiser`; Fig. S3's measured procedure: :mod:`wahwah.experiments.measured_landscape`.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import lru_cache

import numpy as np

from wahwah.control.batch_calibration import calibrate_amplitude, calibrate_stack
from wahwah.control.gates import ANGLE_TOLERANCE, BatchCalibration, calibrate, internal_leakages, rotation_angles
from wahwah.physics.awg import AWG, on_line
from wahwah.physics.batched import fast_propagators
from wahwah.physics.device import Device
from wahwah.physics.model import DrivenTransmon, driven_transmon, f12_shift, frame_shifted
from wahwah.physics.propagate import embed, n_steps, node_times, phase_rotation, untail
from wahwah.physics.pulses import MHZ_PER_RAD_NS, THETAS, Shape, has_area


# Leakage probe (Figs. 2, S2, S3): Q_a in |0>, Q_b in (|0> + i|1>)/sqrt2, so P1b = 0.5.
INITIAL_STATES = {
    "qa": np.array([1.0, 0.0]),
    "qb": np.array([1.0, 1.0j]) / np.sqrt(2.0),
}


@dataclass(frozen=True)
class Panel:
    """Everything one landscape panel (bias point, t_g, theta) needs; rad/ns, ns."""

    op_a: DrivenTransmon
    op_b: DrivenTransmon
    lambda1: float
    tg_ns: float
    theta: float
    sigma_ns: float
    edge_offset: bool
    dt_ns: float
    n_pulses: int
    buffer_ns: float
    n_phases: int
    max_gate_error: float
    beta_start_ns: float
    tol: float
    max_iter: int

    def shape(self, Am: float, fm_MHz: float, beta_ns: float = 1.0) -> Shape:
        return Shape(self.tg_ns, Am, fm_MHz, beta_ns, sigma_ns=self.sigma_ns, edge_offset=self.edge_offset)

    @property
    def phases(self) -> np.ndarray:
        """Phase steps phi (rad), n_phases values in [0, 2 pi)."""
        return 2 * np.pi * np.arange(self.n_phases) / self.n_phases


def make_panel(device: Device, tg_ns: float, theta: str, pulses: dict, numerics: dict, settings: dict,
               drive: str = "qa", spectator: str = "qb") -> Panel:
    """Panel of ``device`` at gate time ``tg_ns`` and angle ``theta`` ('pi' or 'pi/2').

    op_a: transmon ``drive`` under its own carrier (the gate); op_b: ``spectator`` under the same carrier (the
    probe, started in (|0> + i|1>)/sqrt2). The defaults are the paper's pair: Q_a driving, Q_b the spectator.
    Magnus step: ``settings['dt_ns']`` where given (the config's ``landscape.dt_ns``), else ``numerics['dt_ns']``.
    """
    levels = numerics["levels"]
    return Panel(
        op_a=driven_transmon(device, drive, drive, levels), op_b=driven_transmon(device, spectator, drive, levels),
        lambda1=float(device.lambdas(drive, drive, levels)[0]), tg_ns=float(tg_ns), theta=THETAS[theta],
        sigma_ns=pulses["sigma_over_tg"] * float(tg_ns), edge_offset=pulses["edge_offset"],
        dt_ns=settings.get("dt_ns") or numerics["dt_ns"], n_pulses=settings["n_pulses"],
        buffer_ns=settings["buffer_ns"],
        n_phases=settings["n_phases"], max_gate_error=settings["max_gate_error"],
        beta_start_ns=settings["beta_start_ns"], tol=settings["calibration_tol"],
        max_iter=settings["max_iterations"])


@dataclass(frozen=True)
class Envelopes:
    """Unit quadratures of B shapes at the Magnus nodes: Omega_I = A i, Omega_Q = A beta q."""

    first_estimate: np.ndarray  # (B,) area-preserving A_theta, rad/ns (NaN: no area)
    i: np.ndarray  # (B, 2, n)
    q: np.ndarray  # (B, 2, n), for beta = 1 ns
    h: float
    line: AWG | None = None  # the drive line the nodes cover t_g and the tail of (its propagators undo the tail)
    tg_ns: float = 0.0  # the pulses' t_g (with a line: the nodes run on over the tail)


_GAUSS = np.polynomial.legendre.leggauss(64)  # nodes and weights on [-1, 1]


@lru_cache(maxsize=65536)
def _unit_area(tg_ns: float, Am: float, fm_MHz: float, sigma_ns: float, edge_offset: bool) -> float:
    """In-phase area (ns) of the unit shape, cached: every row of a panel shares its f_m values.

    64-point Gauss-Legendre over [0, t_g] (the envelope is smooth there): within 1e-14 of
    ``Shape.area``'s adaptive quadrature for t_g = 8 ... 40 ns and f_m up to 400 MHz, at a
    fraction of its cost (the optimiser asks for a new f_m at every point).
    """
    nodes, weights = _GAUSS
    shape = Shape(tg_ns, Am, fm_MHz, 0.0, sigma_ns=sigma_ns, edge_offset=edge_offset)
    return 0.5 * tg_ns * float(weights @ shape.unit_envelopes(0.5 * tg_ns * (nodes + 1))[0])


@lru_cache(maxsize=4096)
def _unit_envelopes(tg_ns: float, dt_ns: float, Am: float, fm_MHz: float, sigma_ns: float,
                    edge_offset: bool, line: AWG | None = None) -> np.ndarray:
    """(Omega_I, Omega_Q / beta) (2, 2, n) of the unit shape at the Magnus nodes, through the drive ``line``
    (None: none), cached (read-only). The line is linear, so A_m and beta still enter linearly."""
    step = tg_ns / n_steps(tg_ns, dt_ns)  # with a line, the steps of [0, t_g] continue over its tail
    shape = on_line(Shape(tg_ns, Am, fm_MHz, 1.0, sigma_ns=sigma_ns, edge_offset=edge_offset), line, step)
    times, _ = node_times(shape.tg_ns, step)
    out = np.array(shape.unit_envelopes(times))
    out.setflags(write=False)
    return out


def envelopes(panel: Panel, Am, fm_MHz) -> Envelopes:
    """Envelopes and first amplitude estimates of the shapes (Am[k], fm_MHz[k]).

    Envelopes and in-phase areas are linear in A_m: e = e0 + A_m (e1(f_m) - e0), e0 and e1
    those of A_m = 0 and A_m = 1 (one quadrature and one envelope per distinct f_m).
    """
    Am, fm = np.atleast_1d(np.asarray(Am, float)), np.atleast_1d(np.asarray(fm_MHz, float))
    line = panel.op_a.line  # the gate's drive line (the probe shares its carrier and line)
    step = panel.tg_ns / n_steps(panel.tg_ns, panel.dt_ns)
    times, h = node_times(on_line(panel.shape(0.0, 0.0), line, step).tg_ns, step)
    key = (panel.sigma_ns, panel.edge_offset)
    a0 = _unit_area(panel.tg_ns, 0.0, 0.0, *key)
    fs, inverse = np.unique(fm, return_inverse=True)
    a1 = np.array([_unit_area(panel.tg_ns, 1.0, float(f), *key) for f in fs])
    area = a0 + Am * (a1[inverse] - a0)
    first = np.where(has_area(area, panel.tg_ns), panel.theta / (panel.lambda1 * np.where(area > 0, area, 1.0)),
                     np.nan)
    e0 = _unit_envelopes(panel.tg_ns, panel.dt_ns, 0.0, 0.0, *key, line)  # (2 quadratures, 2 nodes, n)
    e1 = np.array([_unit_envelopes(panel.tg_ns, panel.dt_ns, 1.0, float(f), *key, line) for f in fs]) - e0
    quads = e0 + Am[:, None, None, None] * e1[inverse]  # (B, 2, 2, n)
    return Envelopes(first, quads[:, 0], quads[:, 1], h, line, panel.tg_ns)


def propagators(op: DrivenTransmon, env: Envelopes, index, amplitude, beta_ns, qubit_block: bool = False) -> np.ndarray:
    """Propagators (len(index), d, d) of pulses ``index`` of ``env`` with A (rad/ns) and beta (ns).

    ``qubit_block``: only the qubit block (len(index), 2, 2), all a calibration needs.
    """
    a = np.asarray(amplitude, float)[:, None, None]
    b = np.asarray(beta_ns, float)[:, None, None]
    u = fast_propagators(op, a * env.i[index], a * b * env.q[index], env.h, qubit_block=qubit_block)
    if env.line is None:
        return u
    back = np.diag(untail(op, env.line, env.tg_ns, env.h))
    return back[: u.shape[-1], None] * u  # the tail's free evolution undone (propagate.pulse_propagator)


def train_leakage(panel: Panel, u_b: np.ndarray, phases=None) -> np.ndarray:
    """Final P2b (B, len(phases)) of the train of ``panel.n_pulses`` pulses u_b (B, d, d), phases phi, 2 phi, ...

    Pulse j is D_j U D_j^dagger with D_j = exp(i j phi n) and the waits W commute with D,
    so the state is U (W D(-phi) U)^(n-1) D(-phi) psi0 up to a diagonal phase; only the Q_b
    state is carried: a matrix-vector product per pulse and phase.
    """
    phases = panel.phases if phases is None else np.asarray(phases, float)
    op = panel.op_b
    rotate = phase_rotation(op.levels, -phases)  # (P, d): D(-phi)
    step = rotate * np.exp(-1j * op.energies * panel.buffer_ns)  # W D(-phi)
    ut = np.swapaxes(u_b, -1, -2)[:, None]  # (B, 1, d, d): row vectors times U^T
    psi = (rotate * embed(INITIAL_STATES["qb"], op.levels))[None, :, None, :] @ ut  # (B, P, 1, d)
    for _ in range(panel.n_pulses - 1):
        psi = (psi * step[:, None, :]) @ ut
    return np.abs(psi[:, :, 0, 2]) ** 2


def leakage(panel: Panel, env: Envelopes, amplitude, beta_ns) -> tuple[np.ndarray, np.ndarray]:
    """(max over phi of the final P2b, the phi of that maximum) of each pulse of ``env``."""
    u_b = propagators(panel.op_b, env, np.arange(len(env.i)), amplitude, beta_ns)
    p2 = train_leakage(panel, u_b)  # (B, n_phases)
    k = np.argmax(p2, axis=1)
    return p2[np.arange(len(p2)), k], panel.phases[k]


# Robust design: the worst case over delta errors, Q_b's f12 moved with its f01 kept (Q_a's gate
# does not move: the transmons share no coupling).

def delta_offsets(robust_MHz: float, points: int) -> np.ndarray:
    """Offsets (MHz) of delta of a worst case over delta +- ``robust_MHz``: ``points`` spanning it; [0] for 0."""
    return np.linspace(-robust_MHz, robust_MHz, points) if robust_MHz > 0 else np.zeros(1)


def shifted_panel(panel: Panel, offset_MHz: float) -> Panel:
    """``panel`` with Q_b's f12 moved by ``offset_MHz``, f01 kept: delta moves by it, Q_a's gate does not."""
    return replace(panel, op_b=frame_shifted(panel.op_b, f12_shift(panel.op_b.levels, offset_MHz)))


def worst_leakage(panel: Panel, env: Envelopes, amplitude, beta_ns, offsets_MHz) -> np.ndarray:
    """Largest of :func:`leakage`'s max over phi (B,) over the delta offsets ``offsets_MHz``."""
    return np.max([leakage(shifted_panel(panel, o), env, amplitude, beta_ns)[0] for o in offsets_MHz], axis=0)


def worst_map(panel: Panel, Am: np.ndarray, fm_MHz: np.ndarray, grid: dict, offsets_MHz) -> np.ndarray:
    """:func:`worst_leakage` (len(Am), len(fm_MHz)) of the calibrated pulses of a :func:`landscape` grid; NaN where
    it is invalid."""
    out = np.full(grid["max_P2b"].shape, np.nan)
    valid = grid["valid"]
    if valid.any():
        A, F = np.meshgrid(np.asarray(Am, float), np.asarray(fm_MHz, float), indexing="ij")
        out[valid] = worst_leakage(panel, envelopes(panel, A[valid], F[valid]),
                                   grid["A_theta_MHz"][valid] / MHZ_PER_RAD_NS, grid["beta_ns"][valid], offsets_MHz)
    return out


FIELDS = ("max_P2b", "phase_of_max_rad", "gate_error", "internal_leakage", "rotation_angle_rad",
          "A_theta_MHz", "A_first_estimate_MHz", "beta_ns", "x", "valid", "converged", "iterations")


def evaluate(panel: Panel, Am, fm_MHz, x0, beta0) -> dict[str, np.ndarray]:
    """Calibrate the pulses (Am[k], fm_MHz[k]) from (x0 = A / A_est, beta0) and find their leakage.

    Returns arrays of :data:`FIELDS`; max_P2b is NaN where the point is invalid.
    """
    env = envelopes(panel, Am, fm_MHz)
    n = len(env.first_estimate)
    out = {k: np.full(n, np.nan) for k in FIELDS}
    out.update(valid=np.zeros(n, bool), converged=np.zeros(n, bool), iterations=np.zeros(n, int))
    ok = np.flatnonzero(np.isfinite(env.first_estimate) & np.isfinite(x0) & np.isfinite(beta0))
    if not len(ok):
        return out
    est = env.first_estimate

    def propagate(index, x, beta):
        k = ok[index]
        return propagators(panel.op_a, env, k, x * est[k], beta, qubit_block=True)

    cal = calibrate_stack(propagate, panel.theta, np.asarray(x0, float)[ok], np.asarray(beta0, float)[ok],
                          tol=panel.tol, max_iter=panel.max_iter)
    angle = rotation_angles(cal.u)
    _scatter(out, {"gate_error": cal.gate_error, "internal_leakage": internal_leakages(cal.u),
                    "rotation_angle_rad": angle, "A_theta_MHz": cal.x * est[ok] * MHZ_PER_RAD_NS,
                    "A_first_estimate_MHz": est[ok] * MHZ_PER_RAD_NS, "beta_ns": cal.beta_ns, "x": cal.x,
                    "converged": cal.converged, "iterations": cal.iterations}, ok)
    valid = (np.abs(angle - panel.theta) <= ANGLE_TOLERANCE * panel.theta) & (cal.gate_error <= panel.max_gate_error)
    good = ok[valid]
    out["valid"][good] = True
    if len(good):
        sub = Envelopes(est[good], env.i[good], env.q[good], env.h, env.line, env.tg_ns)
        out["max_P2b"][good], out["phase_of_max_rad"][good] = leakage(panel, sub, cal.x[valid] * est[good],
                                                                        cal.beta_ns[valid])
    return out


def _scatter(out: dict, values: dict, index) -> None:
    for key, value in values.items():
        out[key][index] = value


def drag_seed(panel: Panel) -> tuple[float, float]:
    """(A / A_est, beta) of the DRAG pulse by :func:`wahwah.gates.calibrate`: where rows start."""
    shape = panel.shape(0.0, 0.0, panel.beta_start_ns)
    gate = calibrate(panel.op_a, shape, panel.theta, panel.lambda1, panel.dt_ns, tol=panel.tol)
    return gate.amplitude / gate.first_estimate, gate.shape.beta_ns


def grid_axes(settings: dict) -> tuple[np.ndarray, np.ndarray]:
    """(A_m, f_m in MHz) axes of the landscape grid; A_m = 0 is on the grid exactly."""
    Am = np.linspace(settings["Am_min"], settings["Am_max"], settings["n_Am"])
    Am[np.argmin(np.abs(Am))] = 0.0
    return Am, np.linspace(settings["fm_min_MHz"], settings["fm_max_MHz"], settings["n_fm"])


def landscape(panel: Panel, Am: np.ndarray, fm_MHz: np.ndarray, log=None) -> dict[str, np.ndarray]:
    """Arrays of :data:`FIELDS`, each (len(Am), len(fm_MHz)), over the grid."""
    x_seed, beta_seed = drag_seed(panel)
    nf = len(fm_MHz)
    grid = {k: np.full((len(Am), nf), np.nan) for k in FIELDS}
    grid.update(valid=np.zeros(grid["x"].shape, bool), converged=np.zeros(grid["x"].shape, bool),
                iterations=np.zeros(grid["x"].shape, int))
    zero = int(np.argmin(np.abs(Am)))
    # wave w: the rows zero + w and zero - w, each warm-started from the rows nearer A_m = 0
    waves = [[zero]] + [[k for k in (zero + w, zero - w) if 0 <= k < len(Am)] for w in range(1, len(Am))]
    for rows in filter(None, waves):
        guesses = []
        for k in rows:
            x0, b0 = np.full(nf, x_seed), np.full(nf, beta_seed)
            if k != zero:  # from the rows nearer A_m = 0: quadratic, else linear extrapolation, else the neighbour
                s = 1 if k > zero else -1
                rows_in = [np.array([grid["x"][k - j * s], grid["beta_ns"][k - j * s]])
                           for j in range(1, min(abs(k - zero), 3) + 1)]
                guess = rows_in[0]
                if len(rows_in) >= 2:
                    guess = np.where(np.isfinite(rows_in[1]), 2 * rows_in[0] - rows_in[1], guess)
                if len(rows_in) >= 3:
                    guess = np.where(np.isfinite(rows_in[1]) & np.isfinite(rows_in[2]),
                                     3 * rows_in[0] - 3 * rows_in[1] + rows_in[2], guess)
                take = np.isfinite(guess[0])
                x0[take], b0[take] = guess[0][take], guess[1][take]
            guesses.append((x0, b0))
        if rows == [zero] and Am[zero] == 0.0:  # DRAG: f_m does nothing, one pulse for the row
            one = evaluate(panel, [0.0], fm_MHz[:1], guesses[0][0][:1], guesses[0][1][:1])
            out = {key: np.repeat(value, nf) for key, value in one.items()}
        else:
            out = evaluate(panel, np.repeat(Am[rows], nf), np.tile(fm_MHz, len(rows)),
                           np.concatenate([g[0] for g in guesses]), np.concatenate([g[1] for g in guesses]))
        for j, k in enumerate(rows):
            row = {key: value[j * nf: (j + 1) * nf] for key, value in out.items()}
            for key in FIELDS:
                grid[key][k] = row[key]
            if log:
                log(f"A_m = {Am[k]:+.3f}: {row['valid'].sum()}/{nf} valid, "
                    f"min max_P2b = {np.nanmin(row['max_P2b']) if row['valid'].any() else np.nan:.3g}, "
                    f"iterations {row['iterations'].mean():.1f}")
    return grid


def point(panel: Panel, Am: float, fm_MHz: float, x0: float, beta0: float) -> dict:
    """:func:`evaluate` of one point, as a dict of scalars."""
    out = evaluate(panel, [Am], [fm_MHz], [x0], [beta0])
    return {k: v[0].item() for k, v in out.items()}


def calibrate_fixed_beta(panel: Panel, env: Envelopes, beta_ns, x0) -> BatchCalibration:
    """A_theta of the pulses of ``env`` on the panel's target at fixed beta (ns), from x0 = A / A_est.

    :func:`calibrate_amplitude` with the panel's tolerance; the amplitude is ``x * env.first_estimate``.
    """
    est, beta = env.first_estimate, np.asarray(beta_ns, float)

    def propagate(index, x):
        return propagators(panel.op_a, env, index, x * est[index], beta[index], qubit_block=True)

    return calibrate_amplitude(propagate, panel.theta, np.asarray(x0, float), tol=panel.tol, max_iter=panel.max_iter)
