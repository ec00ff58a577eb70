"""Process transfer matrices in the supplement's bases (section "Quantum process tomography").

The 9 x 4 transfer matrix R_pq = Tr[P3_p E(P2_q)] maps the qubit-subspace basis P2
(|0><0|, |1><1|, sx/sqrt2, sy/sqrt2) to the qutrit basis P3; F1 = (R11 + R22 - R31 - R32)/2,
F2 = (R43 + R54)/2 and F_gate = (F1 + F2 + 1)/3.
"""

from __future__ import annotations

import numpy as np

from wahwah.experiments.qpt import qpt_bases
from wahwah.physics.superop import unvec, vec


def transfer_matrix(channel: np.ndarray, levels: int) -> np.ndarray:
    """R (9, 4) of a superoperator (D, D)."""
    p2, p3 = qpt_bases(levels)
    outs = [unvec(channel @ vec(q)) for q in p2]
    return np.real(np.array([[np.trace(p @ o) for o in outs] for p in p3]))


def f1_f2(r: np.ndarray) -> tuple[float, float]:
    """(F1, F2) of a transfer matrix (supplement, Eq. F_gate = (F1 + F2 + 1)/3); of each if r is (..., 9, 4)."""
    return (0.5 * (r[..., 0, 0] + r[..., 1, 1] - r[..., 2, 0] - r[..., 2, 1]),
            0.5 * (r[..., 3, 2] + r[..., 4, 3]))


def f_gate(r: np.ndarray) -> float:
    """Average gate fidelity to the identity of a transfer matrix: (F1 + F2 + 1)/3."""
    f1, f2 = f1_f2(r)
    return (f1 + f2 + 1) / 3


def leaked(r: np.ndarray) -> float:
    """Population outside the qubit subspace for a qubit input, averaged over the six cardinal states: (R31 + R32)/2."""
    return 0.5 * (r[..., 2, 0] + r[..., 2, 1])


def exact_transfer_matrix(outputs: np.ndarray) -> np.ndarray:
    """R (..., 9, 4) from the outputs (..., 4, d, d) of the input basis P2_q: R_pq = Tr(P3_p E(P2_q))."""
    _, p3 = qpt_bases(outputs.shape[-1])
    return np.real(np.einsum("pij,...qji->...pq", np.array(p3), outputs))


def design_matrix(beta: np.ndarray, preparations: list[np.ndarray], pre_rotations: list[np.ndarray]) -> np.ndarray:
    """A (n_V * n_U * 2, 36) with <V_i>_mn = sum_pq R_pq Tr(V_m^dag M_i V_m P3_p) Tr(P2_q rho_n).

    beta (2, 3): the readout's M_i = sum_j beta_ij Pi_j; preparations: ideal U_n (3, 3), rho_n = U_n|0><0|U_n^dag;
    pre_rotations: ideal V_m (3, 3). Rows ordered (m, n, i), columns (p, q) row-major.
    """
    p2, p3 = qpt_bases(3)
    m_ops = [np.diag(b).astype(complex) for b in beta]
    rho = [u[:, :1] @ u[:, :1].conj().T for u in preparations]
    c_in = np.real(np.array([[np.trace(q @ r) for q in p2] for r in rho]))  # (n, q)
    c_out = np.real(np.array([[[np.trace(v.conj().T @ mi @ v @ p) for p in p3] for mi in m_ops]
                              for v in pre_rotations]))  # (m, i, p)
    a = np.einsum("mip,nq->mnipq", c_out, c_in)
    return a.reshape(len(pre_rotations) * len(preparations) * 2, 9 * 4)


def invert_lsq(voltages: np.ndarray, design: np.ndarray) -> np.ndarray:
    """Unweighted least-squares R (9, 4) from voltages (n_V, n_U, 2), as the paper did."""
    r, *_ = np.linalg.lstsq(design, voltages.reshape(-1), rcond=None)
    return r.reshape(9, 4)


def _transfer_maps() -> np.ndarray:
    """A (36, 6, 6) with R_pq = Re Tr(A_pq J) for the Choi matrix J (qubit input (x) qutrit output).

    J = sum_ab |a><b| (x) E(|a><b|), so E(X) = Tr_in[(X^T (x) 1) J] and
    R_pq = Tr(P3_p E(P2_q)) = Tr[(P2_q^T (x) P3_p) J]; rows (p, q) row-major.
    """
    p2, p3 = qpt_bases(3)
    return np.array([np.kron(q[:2, :2].T, p) for p in p3 for q in p2])


def choi_transfer(choi: np.ndarray) -> np.ndarray:
    """R (9, 4) of a Choi matrix (6, 6)."""
    return np.real(np.einsum("kij,ji->k", _transfer_maps(), choi)).reshape(9, 4)


def invert_cptp(voltages: np.ndarray, design: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Least squares over completely positive, trace-preserving qubit -> qutrit channels (cvxpy, Clarabel).

    Returns (R (9, 4), Choi matrix J (6, 6)) with J >= 0 and Tr_out J = 1_2. The cone program of a
    design matrix is built once (the voltages are its parameter), so repeated inversions skip cvxpy's
    canonicalisation.
    """
    import cvxpy as cp  # here, not at import: the other estimators and their importers do without it

    problem, j, v = _cptp_problem(design)
    v.value = np.asarray(voltages, float).reshape(-1)
    problem.solve(solver=cp.CLARABEL, tol_gap_abs=1e-9, tol_gap_rel=1e-9, tol_feas=1e-9, max_iter=500)
    choi = np.asarray(j.value)
    return choi_transfer(choi), choi


_CPTP_PROBLEMS: dict = {}


def _cptp_problem(design: np.ndarray):
    """(problem, Choi variable, voltage parameter) of the CPTP least squares for ``design`` (memoised)."""
    import cvxpy as cp

    key = (design.shape, design.tobytes())
    if key not in _CPTP_PROBLEMS:
        j = cp.Variable((6, 6), hermitian=True)
        v = cp.Parameter(design.shape[0])
        # Re Tr(A J) = <Re A^T, Re J> + <Im A^T, Im J>... written as a linear map on J's entries
        flat = np.array([m.T.reshape(-1) for m in _transfer_maps()])  # Tr(A J) = sum_ij A_ji J_ij
        r = cp.real(flat @ cp.vec(j, order="C"))
        keep = [np.kron(np.eye(2), np.eye(3)[k:k + 1]) for k in range(3)]  # (2, 6): I_2 (x) <k|
        partial = sum(k @ j @ k.T for k in keep)
        problem = cp.Problem(cp.Minimize(cp.sum_squares(design @ r - v)), [j >> 0, partial == np.eye(2)])
        _CPTP_PROBLEMS.clear()  # one design per job: keep only the latest
        _CPTP_PROBLEMS[key] = (problem, j, v)
    return _CPTP_PROBLEMS[key]


def tomography(populations: np.ndarray, channel_out: np.ndarray, readout, beta_cal: np.ndarray, shots: int,
               resamples: int, rng: np.random.Generator, preparations: list, pre_rotations: list) -> list[dict]:
    """Every estimator's transfer matrix and fidelities at each idle time, with bootstrap intervals.

    populations (n_seq, n_t, n_V, n_U, 3), channel_out (n_seq, n_t, 4, d, d) as ``simulate_qpt`` returns
    them; ``readout``: the true measurement model (ReadoutModel) that turns populations into voltages with
    shot noise; ``beta_cal``: the calibrated beta the inversion assumes, with the ideal U_n and V_m as the
    paper did. The sequences are resampled for the intervals of lsq and exact (the CPTP fit, a cone
    program, gets its point estimate only). Returns dicts with t index, estimator, R, F1, F2, F_gate,
    P_leak and the 95 % intervals of F1, F2 and F_gate (:func:`bootstrap_intervals`; NaN for CPTP).
    """
    design = design_matrix(beta_cal, preparations, pre_rotations)
    pinv = np.linalg.pinv(design)
    volts = readout.sample(populations, shots, rng)  # per sequence: (n_seq, n_t, n_V, n_U, 2)
    n_seq = volts.shape[0]
    idx = rng.integers(0, n_seq, size=(resamples, n_seq))
    exact = exact_transfer_matrix(channel_out)  # (n_seq, n_t, 9, 4)
    rows = []
    for t in range(volts.shape[1]):
        v = volts[:, t].mean(axis=0)
        boot_lsq = (pinv @ volts[idx, t].mean(axis=1).reshape(resamples, -1).T).T.reshape(resamples, 9, 4)
        boot_exact = exact[idx, t].mean(axis=1)
        fits = {"lsq": (invert_lsq(v, design), boot_lsq), "cptp": (invert_cptp(v, design)[0], None),
                "exact": (exact[:, t].mean(axis=0), boot_exact)}
        for name, (r, boot) in fits.items():
            f1, f2 = f1_f2(r)
            rows.append({"t_index": t, "estimator": name, "R": r, "F1": f1, "F2": f2, "F_gate": f_gate(r),
                         "P_leak": leaked(r), **bootstrap_intervals(boot)})
    return rows


def bootstrap_intervals(boot: np.ndarray | None, level: float = 0.95) -> dict[str, float]:
    """Percentile intervals ``{q}_ci_low``, ``{q}_ci_high`` of F1, F2 and F_gate over bootstrap R (n, 9, 4).

    ``level``: the central probability (0.95: the 2.5 and 97.5 percentiles). ``boot`` None (an estimator
    without resamples): every bound NaN.
    """
    if boot is None:
        return {f"{q}_ci_{side}": np.nan for q in ("F1", "F2", "F_gate") for side in ("low", "high")}
    f1, f2 = f1_f2(boot)
    out = {}
    for q, values in (("F1", f1), ("F2", f2), ("F_gate", (f1 + f2 + 1) / 3)):
        out[f"{q}_ci_low"], out[f"{q}_ci_high"] = np.quantile(values, [(1 - level) / 2, (1 + level) / 2])
    return out


def idle_model(t_us: np.ndarray, t1_us: float, tphi_us: float) -> dict[str, np.ndarray]:
    """The supplement's true-idling model: F1 = (1 + e^{-t/T1})/2, F2 = e^{-t/(2 T1)} e^{-t^2/T_phi^2}, F_gate."""
    f1 = 0.5 * (1 + np.exp(-t_us / t1_us))
    f2 = np.exp(-t_us / (2 * t1_us) - (t_us / tphi_us) ** 2)
    return {"F1": f1, "F2": f2, "F_gate": (f1 + f2 + 1) / 3}
