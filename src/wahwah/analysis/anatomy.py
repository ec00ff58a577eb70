"""Anatomy of Q_b's error per step in alternating RB with Q_a DRAG pulses (issue 19, §3).

Every number comes from the RB stage's own superoperators (``analysis.leakage_rates``: the target's
channels in its stripped frame, the random gates averaged as the sequences draw them), so each part
is exact for the gate set, not a fit:

* per Q_a pulse kind (theta, axis, sign): the leakage L1 = Tr[P_L E(P_C/2)] of one pulse averaged over
  Q_b's qubit states (a drive phase is a frame rotation, so L1 is the same for every axis and sign),
  from |0_b> and |1_b>, the return from |2_b> to the qubit, and the W&G seepage L2;
* Fig. 2's protocol (n pulses of drive phases phi, 2 phi, ..., each followed by a buffer, both carriers'
  time offsets as played): the leaked population per pulse against phi, averaged over a uniform grid
  of phi (exact for the trigonometric polynomial it is once the grid is finer than twice its degree),
  its extremes, and at the paper's phase;
* the exact EPS (1 - |lambda_dep|)/2 of the averaged step under variants that remove one part at a
  time: decoherence (the same device without it), the induced phase (the best constant virtual Z
  instead of the echo-calibrated one), leakage (the Q_a drive's couplings to Q_b's 1-2 and higher
  transitions switched off); the differences add up to the full EPS by construction;
* the virtual-Z compensation of the Q_a pulses on Q_b: none, echo-calibrated (the RB stage's),
  exact closed-system (the phase of the noiseless pulse's rho_01 element), and the best constant
  pair (alpha_pi, alpha_pi/2) minimising the exact EPS;
* the spread over sequences: a per-sequence score (the mean fidelity over the first data points),
  its correlation with features of the Q_a rotations, and the share of its variance carried by the
  Q_a sequence, the Q_b sequence and their pairing (a crossed design, two-way analysis of variance).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from scipy.optimize import minimize

from wahwah.analysis import leakage_rates as lr
from wahwah.analysis.rb import fit_decays
from wahwah.experiments.rb_sequences import HALF_CHOICES, PULSE, Sequences, phase_of
from wahwah.physics.engine import OpenSystem
from wahwah.physics.superop import vec

THETAS = ("pi", "pi/2")
# (theta, axis, sign) of every Q_a pulse the sequences play: pi (Paulis) and pi/2, about +-x, +-y
PULSE_KINDS = [(theta, axis, sign) for theta in THETAS for _, axis, sign in HALF_CHOICES]


def _ket(levels: int, amplitudes) -> np.ndarray:
    v = np.zeros(levels, dtype=complex)
    v[: len(amplitudes)] = amplitudes
    return v


def qubit_average(levels: int) -> np.ndarray:
    """P_C / 2 (d, d): Q_b's qubit states averaged (the six poles, a 2-design, average to it)."""
    return np.diag(_ket(levels, [0.5, 0.5]))


def fig2_state(levels: int) -> np.ndarray:
    """(|0> + i|1>)/sqrt2 as a density matrix (d, d): Q_b's initial state in Figs. 2, S2 and S3."""
    k = _ket(levels, [1 / np.sqrt(2), 1j / np.sqrt(2)])
    return np.outer(k, k.conj())


def raw_pulse(channels: lr.Channels, carrier: str, theta: str) -> np.ndarray:
    """The joint channel (n, n) of a pulse of ``carrier`` at drive phase 0, without its virtual Z."""
    alpha = channels.comp.get((channels.k, carrier, theta), 0.0)
    return channels.frame(alpha)[:, None] * channels.pulse(carrier, theta, 0.0)


def averaged_pulse(channels: lr.Channels, carrier: str, theta: str, phase: float = 0.0) -> np.ndarray:
    """A pulse's channel (d^2, d^2) on the target, the noise members averaged (stationary in, weighted out)."""
    b, w = lr._collapse(channels.system, channels.k)
    s = raw_pulse(channels, carrier, theta)
    f = channels.frame(phase)
    return w @ (f[:, None] * s * f.conj()[None, :]) @ b


def pulse_rows(channels: lr.Channels, carrier: str) -> list[dict]:
    """Per pulse kind of ``carrier`` (theta, axis, sign): L1 and L2 (Wood & Gambetta, per pulse), the leaked
    population from |0> and |1>, and the return to the qubit from |2> (all dimensionless)."""
    d = channels.system.levels
    rows = []
    for theta, axis, sign in PULSE_KINDS:
        e = averaged_pulse(channels, carrier, theta, phase_of(PULSE, axis, sign))
        l1, l2 = lr.leakage_seepage(e, d)
        pops = lambda rho: np.real((e @ vec(rho))[:: d + 1])  # noqa: E731
        level = lambda i: np.diag(np.eye(d)[i]).astype(complex)  # noqa: E731
        values = {"L1": l1, "P2_from_0": pops(level(0))[2:].sum(), "P2_from_1": pops(level(1))[2:].sum(),
                  "return_from_2": pops(level(2))[:2].sum(), "L2": l2}
        rows += [{"theta": theta, "axis": axis, "sign": sign, "quantity": q, "value": float(v)}
                 for q, v in values.items()]
    return rows


def train_leakage(channels: lr.Channels, carrier: str, theta: str, phases_rad: np.ndarray, n_pulses: int,
                  buffer_ns: float, rho0: np.ndarray) -> np.ndarray:
    """Leaked population (levels >= 2) of the target after ``n_pulses`` pulses of ``carrier`` with drive phases
    j phi (j = 1 ... n), each followed by ``buffer_ns`` (Fig. 2's protocol), from ``rho0``; one per phi (P,).

    Pulse j starts at (j - 1)(t_g + t_b) and reaches the target with phase j phi + (w_k - w_c) t_j, as the
    engine plays it; no virtual Zs.
    """
    gate = channels.pulses[carrier].gate(theta)
    b, w = lr._collapse(channels.system, channels.k)
    s, idle = raw_pulse(channels, carrier, theta), channels.idle(buffer_ns)
    phases = np.asarray(phases_rad, dtype=float)
    v = np.tile(b @ vec(rho0), (len(phases), 1))  # (P, n)
    for j in range(1, n_pulses + 1):
        f = channels.frame(j * phases + gate.offsets[channels.k] * (j - 1) * (gate.tg_ns + buffer_ns))
        f = f.reshape(len(phases), -1)
        v = (idle @ (f * (s @ (f.conj() * v).T).T).T).T
    d = channels.system.levels
    pops = np.real((w @ v.T)[:: d + 1])  # (d, P)
    return pops[2:].sum(axis=0)


def phase_grid(points: int) -> np.ndarray:
    """``points`` phases evenly spaced on [0, 2 pi) (rad)."""
    return 2 * np.pi * np.arange(points) / points


def train_rows(channels: lr.Channels, carrier: str, n_pulses: int, buffer_ns: float, points: int,
               paper_phase_deg: dict) -> tuple[list[dict], list[dict]]:
    """(summary rows, per-phase rows) of Fig. 2's protocol per theta and initial state (``qubit_average``:
    Q_b's states averaged; ``fig2``: the figure's): leaked population per pulse (P2 / n) at the paper's
    phase, its mean, max and min over phi and the phase of the max (deg)."""
    d = channels.system.levels
    grid = phase_grid(points)
    summary, scan = [], []
    for theta in THETAS:
        paper = np.deg2rad(paper_phase_deg[theta])
        for state, rho0 in (("qubit_average", qubit_average(d)), ("fig2", fig2_state(d))):
            p2 = train_leakage(channels, carrier, theta, np.append(grid, paper), n_pulses, buffer_ns, rho0) / n_pulses
            at_paper, p2 = p2[-1], p2[:-1]
            values = {"P2_per_pulse_at_paper_phase": at_paper, "P2_per_pulse_phase_mean": p2.mean(),
                      "P2_per_pulse_phase_max": p2.max(), "P2_per_pulse_phase_min": p2.min()}
            summary += [{"theta": theta, "state": state, "quantity": q, "value": float(v), "unit": "1"}
                        for q, v in values.items()]
            summary += [{"theta": theta, "state": state, "quantity": "phase_of_max", "unit": "deg",
                         "value": float(np.rad2deg(grid[np.argmax(p2)]))},
                        {"theta": theta, "state": state, "quantity": "paper_phase", "unit": "deg",
                         "value": float(paper_phase_deg[theta])},
                        {"theta": theta, "state": state, "quantity": "n_pulses", "unit": "1", "value": float(n_pulses)}]
            scan += [{"theta": theta, "state": state, "phase_deg": float(np.rad2deg(g)), "P2_per_pulse": float(v)}
                     for g, v in zip(grid, p2)]
    return summary, scan


def induced_phase(channels: lr.Channels, carrier: str, theta: str) -> float:
    """The virtual Z alpha (rad, ``experiments.rb.compensation``'s convention) that makes the member-averaged
    pulse's rho_01 -> rho_01 element real and positive: on a noiseless system, the exact closed-system
    compensation of the phase the pulse induces on the target."""
    d = channels.system.levels
    e = averaged_pulse(channels, carrier, theta)
    return float(-np.angle(e[d, d]))  # column stacking: rho_01 sits at 0 + d * 1


def recompensated(channels: lr.Channels, compensation: dict) -> lr.Channels:
    """The same channels under other virtual Zs, every computed matrix reused (a virtual Z after a pulse is a
    diagonal frame: frame(-new) S = frame(old - new) frame(-old) S)."""
    out = object.__new__(type(channels))
    out.__dict__.update(channels.__dict__)
    out.comp, out._memo = dict(compensation), {}
    for key, matrix in channels._memo.items():
        if key[0] == "pulse":
            _, carrier, theta, _ = key
            old = channels.comp.get((channels.k, carrier, theta), 0.0)
            matrix = channels.frame(old - compensation.get((channels.k, carrier, theta), 0.0))[:, None] * matrix
        out._memo[key] = matrix
    return out


def case_model(channels: lr.Channels, carriers: tuple, pauli_set: str, tg_ns: float, tb_ns: float) -> lr.CaseModel:
    """The alternating case's slots at one t_b (the other carrier centred in each buffer)."""
    return lr.CaseModel(channels, carriers, pauli_set, tg_ns, (tb_ns - tg_ns) / 2)


def step_of(channels: lr.Channels, carriers: tuple, pauli_set: str, tg_ns: float, tb_ns: float) -> dict:
    """``leakage_rates.step_quantities`` of the averaged step (eps_exact, L1, L2, subspace_error, ...)."""
    model = case_model(channels, carriers, pauli_set, tg_ns, tb_ns)
    return lr.step_quantities(lr.averaged_step(model), channels.system.levels)


def with_spectator_phases(compensation: dict, target: str, carrier: str, alphas) -> dict:
    """``compensation`` with the virtual Zs (alpha_pi, alpha_pi/2) (rad) that ``carrier``'s pulses leave on ``target``."""
    return {**compensation, **{(target, carrier, theta): float(a) for theta, a in zip(THETAS, alphas)}}


def best_constant_phase(channels: lr.Channels, carrier: str, carriers: tuple, pauli_set: str, tg_ns: float,
                        tb_ns: float, start, span_rad: float = 0.0, points: int = 1,
                        evaluations: int = 20) -> tuple[np.ndarray, float, int]:
    """The constant virtual Zs (alpha_pi, alpha_pi/2) (rad) of ``carrier``'s pulses on the target that minimise the
    exact EPS: a ``points`` x ``points`` grid of +-``span_rad`` around ``start`` (skipped for points 1), then
    Nelder-Mead from its best point with at most ``evaluations`` evaluations. Returns (alphas, EPS, evaluations)."""
    count = [0]

    def eps(alphas) -> float:
        count[0] += 1
        comp = with_spectator_phases(channels.comp, channels.k, carrier, alphas)
        return step_of(recompensated(channels, comp), carriers, pauli_set, tg_ns, tb_ns)["eps_exact"]

    start = np.asarray(start, dtype=float)
    best, best_eps = start, eps(start)
    if points > 1:
        offsets = np.linspace(-span_rad, span_rad, points)
        for a in offsets:
            for b in offsets:
                x = start + np.array([a, b])
                value = eps(x)
                if value < best_eps:
                    best, best_eps = x, value
    if evaluations > 0:
        step = max(span_rad / max(points - 1, 1), 0.02)
        simplex = np.array([best, best + [step, 0.0], best + [0.0, step]])
        res = minimize(eps, best, method="Nelder-Mead",
                       options={"maxfev": evaluations, "initial_simplex": simplex, "xatol": 1e-4, "fatol": 1e-7})
        if res.fun < best_eps:
            best, best_eps = np.asarray(res.x), float(res.fun)
    return best, float(best_eps), count[0]


def without_leakage_coupling(system: OpenSystem, drive: str, transmon: str) -> OpenSystem:
    """A copy of ``system`` whose ``drive`` couples to ``transmon``'s 0-1 transition only (lambda_l = 0, l >= 2)."""
    dev = system.device
    couplings = {d: dict(c) for d, c in dev.couplings.items()}
    couplings[drive][transmon] = [float(dev.couplings[drive][transmon][0])] + [0.0] * (system.levels - 2)
    return replace(system, device=replace(dev, couplings=couplings), _idle_l0={})


def split_rows(eps: dict) -> list[dict]:
    """The exact EPS split into parts by removing one at a time (``eps`` of the variants ``full``, ``closed``
    (no decoherence), ``closed_best_phase`` (and the best constant virtual Z), ``closed_no_leakage`` (and no
    coupling to Q_b's leakage transitions, its own exact virtual Z)); the parts add up to ``full``."""
    parts = {"decoherence": eps["full"] - eps["closed"],
             "induced_phase": eps["closed"] - eps["closed_best_phase"],
             "leakage": eps["closed_best_phase"] - eps["closed_no_leakage"],
             "remainder": eps["closed_no_leakage"]}
    rows = [{"quantity": f"eps_{k}", "value": float(v)} for k, v in parts.items()]
    rows.append({"quantity": "eps_total", "value": float(eps["full"])})
    return rows


# ---- the spread over sequences -------------------------------------------------------------------------------

def score(fidelity: np.ndarray, n_pi2: np.ndarray, first_points: int) -> np.ndarray:
    """Per-sequence score (...,): the mean fidelity over the first ``first_points`` data points (the paper fits
    its decays to the first ten) of per-sequence fidelities (..., m) at ``n_pi2`` (m,)."""
    k = min(first_points, len(n_pi2))
    return fidelity[..., :k].mean(axis=-1)


def sequence_features(qa: Sequences, n_max: int) -> dict[str, np.ndarray]:
    """Per sequence (S,): features of Q_a's rotations in P_0 H_1 P_1 ... H_n P_n (n = n_max): the number of its
    pi pulses (``n_pi``; every step has one pi/2), of pulses per axis and sign (``n_<axis><sign>``), and the
    fraction of consecutive Q_a pulses whose drive phases differ by 0, 90, 180, 270 deg (``dphi_<deg>``)."""
    s = qa.n_sequences
    out = {"n_pi": (qa.pauli_code[:, : n_max + 1] == PULSE).sum(axis=1).astype(float)}
    kinds = {f"n_{axis}{'+' if sign > 0 else '-'}": phase_of(PULSE, axis, sign) for _, axis, sign in HALF_CHOICES}
    phases = []
    for i in range(s):
        seq = []
        for k in range(n_max + 1):
            if k > 0:
                seq.append(qa.half_phase[i, k])
            if qa.pauli_code[i, k] == PULSE:
                seq.append(qa.pauli_phase[i, k])
        phases.append(np.array(seq))
    for name, ph in kinds.items():
        out[name] = np.array([np.isclose(np.mod(p - ph, 2 * np.pi), 0.0, atol=1e-9).sum() for p in phases], float)
    quarter = [np.round(np.mod(np.diff(p), 2 * np.pi) / (np.pi / 2)).astype(int) % 4 for p in phases]
    for q in range(4):
        out[f"dphi_{90 * q}"] = np.array([np.mean(d == q) for d in quarter])
    return out


def correlation(x: np.ndarray, y: np.ndarray) -> float:
    """Pearson's r (nan where either is constant)."""
    if np.std(x) == 0 or np.std(y) == 0:
        return float("nan")
    return float(np.corrcoef(x, y)[0, 1])


def sequence_rows(n_pi2: np.ndarray, fidelity: np.ndarray, leaked: np.ndarray, features: dict,
                  first_points: int, extremes: int) -> list[dict]:
    """Rows of the spread over S sequences (fidelity, leaked population (S, m) at ``n_pi2``): per sequence its
    score, mean leaked population, the paper's leakage-form EPS of its own curve and its features; then
    the spread of the score, each feature's correlation with it, and each feature's mean over the
    ``extremes`` worst and best sequences."""
    y = score(fidelity, n_pi2, first_points)
    p2 = score(leaked, n_pi2, first_points)
    fits = fit_decays(np.tile(np.asarray(n_pi2, float), (len(fidelity), 1)), fidelity, "leakage")
    per = {"score": y, "mean_P2": p2, "eps_fit": np.array([f["eps"] for f in fits]), **features}
    rows = [{"sequence": int(i), "quantity": q, "value": float(v[i])} for q, v in per.items() for i in range(len(y))]
    order = np.argsort(y)
    worst, best = order[:extremes], order[-extremes:]
    rows += [{"quantity": "score_mean", "value": float(y.mean())}, {"quantity": "score_std", "value": float(y.std(ddof=1))},
             {"quantity": "score_min", "value": float(y.min())}, {"quantity": "score_max", "value": float(y.max())}]
    for q, v in per.items():
        if q == "score":
            continue
        rows += [{"quantity": f"corr_score_{q}", "value": correlation(v, y)},
                 {"quantity": f"worst_mean_{q}", "value": float(v[worst].mean())},
                 {"quantity": f"best_mean_{q}", "value": float(v[best].mean())}]
    return rows


def variance_shares(y: np.ndarray) -> dict[str, float]:
    """Two-way analysis of variance of a crossed design y (I, J) (row: Q_a sequence, column: Q_b sequence):
    the shares of the total sum of squares carried by the rows, the columns and their pairing (sum 1)."""
    grand = y.mean()
    rows, cols = y.mean(axis=1), y.mean(axis=0)
    total = ((y - grand) ** 2).sum()
    ss_a = y.shape[1] * ((rows - grand) ** 2).sum()
    ss_b = y.shape[0] * ((cols - grand) ** 2).sum()
    return {"share_qa_sequence": float(ss_a / total), "share_qb_sequence": float(ss_b / total),
            "share_pairing": float((total - ss_a - ss_b) / total)}


# ---- the stage ---------------------------------------------------------------------------------------------------

COLUMNS = ["part", "quantity", "variant", "theta", "axis", "sign", "state", "phase_deg", "sequence", "value", "unit"]


def _rows(part: str, rows: list[dict], unit: str = "1", **extra) -> list[dict]:
    return [{"part": part, "unit": unit, **extra, **r} for r in rows]


def anatomy(system: OpenSystem, table, case, pauli_set: str, tg_ns: float, tb_ns: float, sequences: dict,
            observed: dict, settings: dict, train: dict, rb: dict, exact: dict | None = None, cache_dir=None,
            log=print) -> tuple[list[dict], list[dict]]:
    """The anatomy's rows (``COLUMNS``) and the per-sequence curves of one alternating case (target Q_b).

    ``system``: the RB stage's open system; ``table``: its gate set (results/rb/gates/tg<t>.csv);
    ``sequences[c]``: the stage's drawn sequences; ``observed``: its per-sequence arrays of this case and
    t_b (``n_pi2`` (m,), ``fidelity``, ``P2_target`` (S, m)); ``settings``: protocol.anatomy; ``train``:
    Fig. 2's protocol (n_pulses, buffer_ns, phase_step_deg per theta); ``rb``: the config's rb section;
    ``exact``: the exact expected decay (``n_pi2``, ``fidelity``, ``P2``) added to the curves.
    """
    from wahwah.experiments.anatomy import crossed_rb
    from wahwah.experiments.rb import compensation, pulse_pairs
    from wahwah.physics.engine import noiseless

    target, other = "qb", "qa"
    carriers = case.carriers
    mine = table[[any((r.carrier, r.envelope, r.parameters) == d for d in case.drives) for r in table.itertuples()]]
    comp = compensation(mine, case, rb["virtual_z"])
    echo = [comp.get((target, other, th), 0.0) for th in THETAS]

    def channels(s: OpenSystem, c: dict, pairs: dict | None = None) -> lr.Channels:
        pairs = pairs or pulse_pairs(s, mine, cache_dir)
        return lr.Channels(s, target, {d[0]: pairs[d] for d in case.drives}, c)

    pulses = pulse_pairs(system, mine, cache_dir)
    full = channels(system, comp, pulses)
    closed = channels(noiseless(system), comp)
    no_leak = channels(without_leakage_coupling(noiseless(system), other, target), comp)
    rows = _rows("pulse", pulse_rows(full, other))
    summary, scan = train_rows(full, other, train["n_pulses"], train["buffer_ns"], settings["phases"],
                               train["phase_step_deg"])
    rows += [{"part": "fig2_train", **r} for r in summary]
    rows += _rows("fig2_train", [{**r, "quantity": "P2_per_pulse", "value": r.pop("P2_per_pulse")} for r in scan])
    log(f"per-pulse leakage and Fig. 2's train: {len(rows)} rows")

    # compensation schemes on the full model
    exact_phase = [induced_phase(closed, other, th) for th in THETAS]
    search = settings["phase_search"]
    best_closed, _, n_closed = best_constant_phase(closed, other, carriers, pauli_set, tg_ns, tb_ns,
                                                   exact_phase, np.deg2rad(search["span_deg"]), search["points"],
                                                   search["closed_evaluations"])
    best, _, n_open = best_constant_phase(full, other, carriers, pauli_set, tg_ns, tb_ns, best_closed, 0.0, 1,
                                          search["open_evaluations"])
    log(f"best constant phase: {n_closed} closed and {n_open} open evaluations")
    schemes = {"none": [0.0, 0.0], "echo": echo, "exact_closed": exact_phase, "best_constant": best}
    steps = {}
    for name, alphas in schemes.items():
        q = step_of(recompensated(full, with_spectator_phases(comp, target, other, alphas)), carriers, pauli_set,
                    tg_ns, tb_ns)
        steps[name] = q
        rows += _rows("compensation", [{"quantity": f"alpha_{th}", "value": float(np.rad2deg(a))}
                                       for th, a in zip(THETAS, alphas)], unit="deg", variant=name)
        rows += _rows("compensation", [{"quantity": "eps_exact", "value": q["eps_exact"]}], variant=name)
        log(f"compensation {name}: alpha = {np.rad2deg(alphas).round(2)} deg, eps_exact = {q['eps_exact']:.5f}")

    # the split: remove decoherence, then the induced phase, then the leakage
    variants = {"full": steps["echo"],
                "closed": step_of(closed, carriers, pauli_set, tg_ns, tb_ns),
                "closed_best_phase": step_of(recompensated(closed, with_spectator_phases(comp, target, other,
                                                                                          best_closed)),
                                             carriers, pauli_set, tg_ns, tb_ns)}
    no_leak_phase = [induced_phase(no_leak, other, th) for th in THETAS]
    variants["closed_no_leakage"] = step_of(recompensated(no_leak, with_spectator_phases(comp, target, other,
                                                                                        no_leak_phase)),
                                            carriers, pauli_set, tg_ns, tb_ns)
    for name, q in variants.items():
        rows += _rows("step", [{"quantity": k, "value": float(q[k])}
                               for k in ("eps_exact", "L1", "L2", "subspace_error", "lambda_leak")], variant=name)
    per_pulse = {th: next(r["value"] for r in rows if r["part"] == "pulse" and r["theta"] == th
                          and r["quantity"] == "L1") for th in THETAS}
    rows += _rows("step", [{"quantity": "L1_from_pulses", "value": per_pulse["pi/2"] + lr.pulse_probability(
        pauli_set, "pauli") * per_pulse["pi"]}, {"quantity": "half_L1", "value": variants["full"]["L1"] / 2}],
        variant="full")
    rows += _rows("split", split_rows({k: v["eps_exact"] for k, v in variants.items()}))
    log("split: " + ", ".join(f"{r['quantity']} {r['value']:.5f}" for r in rows if r["part"] == "split"))

    # the spread over the stage's sequences, and the crossed design
    n, f, p2 = observed["n_pi2"], observed["fidelity"], observed["P2_target"]
    k = min(settings["first_points"], len(n))
    n_max = int(n[k - 1])
    qa = sequences[other].truncated(int(n.max()))
    extremes = max(1, min(settings["extremes"], len(f) // 2))
    rows += _rows("sequences", sequence_rows(n, f, p2, sequence_features(qa, n_max), k, extremes))
    mean_fit = fit_decays(np.asarray(n, float)[None], f.mean(axis=0)[None], "leakage")[0]
    rows += _rows("sequences", [{"quantity": "eps_fit_of_mean", "value": mean_fit["eps"]},
                                {"quantity": "A_fit_of_mean", "value": mean_fit["A"]},
                                {"quantity": "score_points", "value": float(k)},
                                {"quantity": "score_n_max", "value": float(n_max)}])
    cross = settings["crossed"]
    nc, fc, _ = crossed_rb(system, case, target, pulses, sequences, comp, tg_ns, tb_ns, 1e3 * rb["span_us"],
                           rb["data_points"], cross["qa_sequences"], cross["qb_sequences"])
    shares = variance_shares(score(fc, nc, k))
    rows += _rows("crossed", [{"quantity": q, "value": v} for q, v in shares.items()]
                  + [{"quantity": "qa_sequences", "value": float(fc.shape[0])},
                     {"quantity": "qb_sequences", "value": float(fc.shape[1])}])
    log("crossed design: " + ", ".join(f"{q} {v:.3f}" for q, v in shares.items()))
    curves = [{"curve": "sequence", "sequence": int(s), "n_pi2": int(x), "fidelity": float(f[s, j]),
               "P2": float(p2[s, j])} for s in range(len(f)) for j, x in enumerate(n)]
    curves += [{"curve": "mean", "sequence": -1, "n_pi2": int(x), "fidelity": float(f[:, j].mean()),
                "P2": float(p2[:, j].mean())} for j, x in enumerate(n)]
    if exact is not None:
        curves += [{"curve": "exact", "sequence": -1, "n_pi2": int(x), "fidelity": float(a), "P2": float(b)}
                   for x, a, b in zip(exact["n_pi2"], exact["fidelity"], exact["P2"])]
        at = np.interp(n, exact["n_pi2"], exact["fidelity"])
        z = (f.mean(axis=0) - at) / np.maximum(f.std(axis=0, ddof=1) / np.sqrt(len(f)), 1e-12)
        rows += _rows("sequences", [
            {"quantity": "mean_minus_exact_max", "value": float(np.abs(f.mean(axis=0) - at).max())},
            {"quantity": "mean_minus_exact_max_z", "value": float(np.abs(z[1:]).max())}])  # N = 0: no spread
    return rows, curves
