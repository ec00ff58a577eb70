"""One standard-RB sequence of Q_b: the engine (simulate_rb) against one QuTiP master equation.

Run: OMP_NUM_THREADS=1 python benchmarks/bench_rb.py [--levels 4] [--repeats 5]  (2-4 min, mostly mesolve)

A 4 us standard-RB sequence of Q_b (its calibrated 16 ns DRAG pi and pi/2 pulses, t_b =
2 ns, data points N = 0 ... N_max) is propagated

(a) by the engine: ``simulate_rb`` with one sequence and every data point, the open system
    holding ONE ensemble member per transmon. The member is one node of the Table S2
    quasi-static Gauss-Hermite ensemble (the node nearest ``--member-sigma`` sigma), given
    weight 1: the engine then integrates exactly one Lindblad equation, H0 + delta n with
    Table S2's collapse operators, like one mesolve. (sigma = 0 would also give one
    member, but only delta = 0; a node with delta != 0 also checks that the detuning
    enters both sides alike.)
(b) by QuTiP: Q_b alone, the same H = driven_transmon(device, "qb", "qb", levels) + delta n,
    the same collapse operators and the same drive (superop.shape_drive of each pulse, with
    its drive phase, its frame phase from virtual Zs and the compensation, and its
    start-time offset (w_b - w_c) t0, zero for Q_b's own carrier). The schedule is rebuilt
    here from the sequence definition (rb_sequences: N = P_0 H_1 P_1 ... H_{N-1} P_{N-1}
    R_N P_N, slot j at j (t_g + t_b), a virtual Z of angle a giving later pulses phase -a),
    not taken from the engine. The data points share the trunk P_0 H_1 ... P_{N-1}: it is
    integrated once, its state stored at the branch times (2N - 1)(t_g + t_b), and each
    data point continues from there with R_N P_N. The master equation is integrated
    piecewise, restarted at every pulse edge (the truncated Gaussian jumps there), with
    DOP853 (which never evaluates the right-hand side outside the interval asked for),
    atol 1e-10, rtol 1e-9 and max_step t_g/320.

Reports max_N |F_engine(N) - F_mesolve(N)| (goal <= 1e-5; exit status 1 if worse), the wall
times (engine: median of ``--repeats`` with the gate superoperators cached, their one-off
construction timed apart; mesolve: ``--mesolve-repeats`` runs) and the speed ratio (goal >= 100).
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np
import qutip
import yaml

from wahwah.config.runconfig import validate_run_config
from wahwah.control.gates import calibrate, pulse_virtual_z
from wahwah.experiments.rb import PulsePair, simulate_rb
from wahwah.experiments.rb_sequences import (PAULI_SETS, PULSE, VIRTUAL_Z, draw_sequences, n_max_for,
                                             seed_for)
from wahwah.physics.decoherence import collapse_operators
from wahwah.physics.device import TRANSMONS, load_device
from wahwah.physics.engine import OpenSystem, gate_superops, open_system
from wahwah.physics.model import driven_transmon, number_operator
from wahwah.physics.pulses import THETAS, Shape
from wahwah.physics.superop import shape_drive

ROOT = Path(__file__).resolve().parents[1]
AGREEMENT_GOAL = 1e-5
SPEED_GOAL = 100.0
TABLE_S3_QB_BETA_NS = 0.7  # Q_b DRAG at bias point 1, t_g = 16 ns (config/config.yaml, pulses.table)


def median_time(fn, repeats: int) -> tuple[float, object]:
    """(median wall time over ``repeats`` calls in s, the last result)."""
    times, out = [], None
    for _ in range(repeats):
        start = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - start)
    return float(np.median(times)), out


def single_member_system(device, levels: int, dt_ns: float, t_max_us: float, quadrature_tol: float,
                         member_sigma: float) -> tuple[OpenSystem, dict]:
    """Table S2 quasi-static noise, but only the ensemble node nearest member_sigma * sigma (weight 1)."""
    full = open_system(device, levels, dt_ns, t_max_us, quadrature_tol)
    index = {k: int(np.argmin(np.abs(full.detunings[k] - member_sigma * full.noise[k].sigma))) for k in TRANSMONS}
    system = OpenSystem(device, levels, dt_ns, full.noise, {k: full.detunings[k][[index[k]]] for k in TRANSMONS},
                        {k: np.ones(1) for k in TRANSMONS}, {k: None for k in TRANSMONS})
    return system, {k: (index[k], len(full.detunings[k])) for k in TRANSMONS}


def schedule(seqs, n_max: int, tg: float, tb: float, alpha: dict) -> tuple[list, list]:
    """Slots of the trunk and of each data point's branch, rebuilt from the sequence definition.

    A slot is (start ns, theta, code, drive phase incl. frame) and runs t_g + t_b. Returns
    (trunk slots up to P_{n_max - 1}, branches[N] = (index into the trunk where N branches
    off, its slots R_N P_N)). ``alpha[theta]``: the frame update after each pulse (virtual-Z
    compensation; later pulses get phase + alpha); a virtual Z of angle a: later phase - a.
    """
    period = tg + tb
    trunk, branches, frame = [], [], 0.0

    def slot(j, theta, code, phase, f):
        drive = phase + f if code == PULSE else 0.0
        if code == VIRTUAL_Z:
            f -= phase
        elif code == PULSE:
            f += alpha.get(theta, 0.0)
        return (j * period, theta, int(code), drive), f

    s = {"pauli": (seqs.pauli_code[0], seqs.pauli_phase[0]), "pi2": (seqs.half_code[0], seqs.half_phase[0]),
         "recovery": (seqs.recovery_code[0], seqs.recovery_phase[0])}
    for k in range(n_max + 1):
        j = len(trunk)  # slots so far: 2k - 1 for k >= 1
        if k == 0:
            p, _ = slot(0, "pi", s["pauli"][0][0], s["pauli"][1][0], frame)
            branches.append((0, [p]))
        else:
            r, f = slot(j, "pi/2", s["recovery"][0][k], s["recovery"][1][k], frame)
            p, _ = slot(j + 1, "pi", s["pauli"][0][k], s["pauli"][1][k], f)
            branches.append((j, [r, p]))
        if k == n_max:
            break
        if k > 0:
            h, frame = slot(j, "pi/2", s["pi2"][0][k], s["pi2"][1][k], frame)
            trunk.append(h)
            j += 1
        p, frame = slot(j, "pi", s["pauli"][0][k], s["pauli"][1][k], frame)
        trunk.append(p)
    return trunk, branches


class QutipRB:
    """Q_b alone under one time-dependent Lindblad master equation, integrated slot by slot."""

    def __init__(self, system: OpenSystem, gates: dict, tg: float, tb: float, atol: float, rtol: float,
                 max_step: float):
        d = system.levels
        op = driven_transmon(system.device, "qb", "qb", d)
        n = qutip.Qobj(np.diag(number_operator(d)))
        self.offset = system.offset("qb", "qb")  # w_b - w_c (0 for Q_b's own carrier)
        self.gates, self.tg, self.tb, self.levels = gates, tg, tb, d

        def zero(t):
            return 0.0, 0.0

        self.zero = zero
        def omega_i(t, drive):
            return float(drive(t)[0])

        def omega_q(t, drive):
            return float(drive(t)[1])

        h = qutip.QobjEvo([qutip.Qobj(op.h0) + float(system.detunings["qb"][0]) * n,
                           [qutip.Qobj(op.hx), omega_i], [qutip.Qobj(op.hy), omega_q]], args={"drive": zero})
        self.solver = qutip.MESolver(h, collapse_operators(system.noise["qb"], d),
                                     options={"method": "dop853", "atol": atol, "rtol": rtol, "max_step": max_step,
                                              "nsteps": 10**8, "normalize_output": False, "progress_bar": ""})

    def run_slots(self, rho: qutip.Qobj, slots: list, keep: set | None = None) -> tuple[qutip.Qobj, dict]:
        """``rho`` at the first slot's start through ``slots``; the states before the slots in ``keep``."""
        kept = {}
        t = slots[0][0] if slots else 0.0
        self.solver.start(rho, t)
        for i, (t0, theta, code, phase) in enumerate(slots):
            if keep is not None and i in keep:
                kept[i] = rho
            assert t == t0
            if code == PULSE:
                shape, amp = self.gates[theta]
                drive = shape_drive(shape, amp, phase, self.offset, t0)
                assert (t0 + self.tg) - t0 <= shape.tg_ns  # the last stage is still inside the envelope
                rho = self.solver.step(t0 + self.tg, args={"drive": drive})
                rho = self.solver.step(t0 + self.tg + self.tb, args={"drive": self.zero})
            else:  # identity or virtual Z: an idle of t_g + t_b
                rho = self.solver.step(t0 + self.tg + self.tb, args={"drive": self.zero})
            t = t0 + self.tg + self.tb
        if keep is not None and len(slots) in keep:
            kept[len(slots)] = rho
        return rho, kept

    def populations(self, trunk: list, branches: list) -> np.ndarray:
        """(n_points, d) populations at the end of each data point's sequence."""
        ground = qutip.ket2dm(qutip.basis(self.levels, 0))
        starts = {b[0] for b in branches}
        _, kept = self.run_slots(ground, trunk, keep=starts)
        kept[0] = ground
        out = []
        for start, slots in branches:
            rho, _ = self.run_slots(kept[start], slots)
            out.append(np.real(np.diag(rho.full())))
        return np.array(out)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--levels", type=int, default=None, help="levels per transmon (default: config numerics)")
    parser.add_argument("--repeats", type=int, default=5, help="engine repeats (median reported)")
    parser.add_argument("--mesolve-repeats", type=int, default=1)
    parser.add_argument("--pauli-set", default="corrected", choices=list(PAULI_SETS),
                        help="corrected (default) has virtual Z_pi Paulis, so frame phases are exercised")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--tg-ns", type=float, default=16.0)
    parser.add_argument("--tb-ns", type=float, default=2.0)
    parser.add_argument("--span-us", type=float, default=4.0)
    parser.add_argument("--member-sigma", type=float, default=1.0,
                        help="use the quasi-static node nearest this many sigma (Table S2 sigma of each transmon)")
    parser.add_argument("--no-compensation", action="store_true",
                        help="pass compensation={} (default: each Q_b gate's own virtual Z is compensated)")
    parser.add_argument("--dt-ns", type=float, default=None, help="Magnus step of the superoperators (default: config)")
    args = parser.parse_args()

    os.chdir(ROOT)
    cfg, _ = validate_run_config(yaml.safe_load((ROOT / "config/config.yaml").read_text()), ["config/config.yaml"])
    dec = cfg["decoherence"]
    levels = args.levels or cfg["numerics"]["levels"]
    dt = args.dt_ns or dec["superop_dt_ns"]
    tg, tb = args.tg_ns, args.tb_ns
    device = load_device(ROOT / cfg["device"], 1)
    system, picked = single_member_system(device, levels, dt, args.span_us, dec["quadrature_tol"], args.member_sigma)

    op = driven_transmon(device, "qb", "qb", levels)
    lam1 = device.lambdas("qb", "qb", levels)[0]
    gates, alpha = {}, {}
    for theta in ("pi", "pi/2"):
        g = calibrate(op, Shape(tg, beta_ns=TABLE_S3_QB_BETA_NS), THETAS[theta], lam1, cfg["numerics"]["dt_ns"],
                      fix_beta=True, tol=cfg["calibration"]["xtol"])
        gates[theta] = (g.shape, g.amplitude)
        alpha[theta] = 0.0 if args.no_compensation else pulse_virtual_z(op, g.shape, g.amplitude, THETAS[theta],
                                                                          cfg["numerics"]["dt_ns"])
    compensation = {("qb", "qb", th): a for th, a in alpha.items() if a}

    n_max = n_max_for(1e3 * args.span_us, tg, tb)
    seqs = draw_sequences("qb", args.pauli_set, n_max, 1, 1, seed_for(args.seed, "qb", args.pauli_set))
    points = np.arange(n_max + 1)

    start = time.perf_counter()
    sops = {th: gate_superops(system, shape, amp, "qb") for th, (shape, amp) in gates.items()}
    t_superops = time.perf_counter() - start
    pair = {"qb": PulsePair(sops["pi"], sops["pi/2"])}
    simulate_rb(system, {"qb": seqs}, pair, tb, points, compensation)  # warm-up (idle eigendecompositions)
    t_engine, result = median_time(lambda: simulate_rb(system, {"qb": seqs}, pair, tb, points, compensation),
                                   args.repeats)
    f_engine = result.fidelity("qb")[0]
    p_engine = result.populations["qb"][0]

    ref = QutipRB(system, gates, tg, tb, atol=1e-10, rtol=1e-9, max_step=tg / 320)
    trunk, branches = schedule(seqs, n_max, tg, tb, alpha)
    t_mesolve, p_mesolve = median_time(lambda: ref.populations(trunk, branches), args.mesolve_repeats)
    level = seqs.ideal_level[0]
    f_mesolve = p_mesolve[np.arange(len(points)), level]

    diff = np.abs(f_engine - f_mesolve)
    pop_diff = np.max(np.abs(p_engine - p_mesolve))
    worst = int(np.argmax(diff))
    ratio, ratio_cold = t_mesolve / t_engine, t_mesolve / (t_engine + t_superops)
    n_pulses = sum(1 for s in trunk if s[2] == PULSE) + sum(1 for s in branches[-1][1] if s[2] == PULSE)
    n_vz = int((seqs.pauli_code[0] == VIRTUAL_Z).sum())
    print(f"Q_b standard RB, one sequence ({args.pauli_set} Paulis, seed {args.seed}): t_g = {tg} ns, t_b = {tb} ns, "
          f"span {args.span_us} us, N = 0..{n_max} ({len(points)} data points; N_max sequence "
          f"{(2 * n_max + 1) * (tg + tb):.0f} ns, {n_pulses} pulses; {n_vz} virtual Z_pi in the Paulis)")
    print(f"levels {levels}, superop dt {dt} ns; DRAG beta {TABLE_S3_QB_BETA_NS} ns (Table S3), "
          f"A_pi = {gates['pi'][1]:.6f}, A_pi/2 = {gates['pi/2'][1]:.6f} rad/ns; compensation "
          + (", ".join(f"{th}: {np.rad2deg(a):+.4f} deg" for th, a in alpha.items()) if compensation else "none"))
    for k in TRANSMONS:
        i, m = picked[k]
        print(f"  {k}: quasi-static member {i} of {m}, delta = {system.detunings[k][0]:+.6e} rad/ns "
              f"({system.detunings[k][0] / system.noise[k].sigma:+.3f} sigma), T1 {system.noise[k].T1_ns:.0f} ns, "
              f"T1_21 {system.noise[k].T1_21_ns:.0f} ns, gamma_phi {system.noise[k].gamma_phi:.4e}/ns")
    print()
    print(f"{'N':>4} {'level':>5} {'F_engine':>12} {'F_mesolve':>12} {'|dF|':>10} {'P2+ engine':>11}")
    shown = sorted(set(np.linspace(0, n_max, 12).round().astype(int)) | {worst})
    for j in shown:
        print(f"{points[j]:4d} {level[j]:5d} {f_engine[j]:12.8f} {f_mesolve[j]:12.8f} {diff[j]:10.2e} "
              f"{p_engine[j, 2:].sum():11.2e}")
    print()
    ok_f, ok_speed = diff.max() <= AGREEMENT_GOAL, ratio >= SPEED_GOAL
    print(f"max_N |F_engine - F_mesolve| = {diff.max():.3e} at N = {points[worst]} (goal <= {AGREEMENT_GOAL:g}: "
          f"{'ok' if ok_f else 'FAIL'}); max |population difference| over N and levels = {pop_diff:.3e}")
    print(f"engine simulate_rb (superoperators cached): {1e3 * t_engine:9.2f} ms  (median of {args.repeats}, both "
          f"transmons propagated)")
    print(f"engine gate superoperators, once:          {1e3 * t_superops:9.2f} ms  (pi and pi/2, both transmons)")
    print(f"mesolve (Q_b only, trunk + {len(branches)} branches):   {t_mesolve:9.2f} s   "
          f"(median of {args.mesolve_repeats})")
    print(f"speed ratio mesolve / engine: {ratio:.0f}x (goal >= {SPEED_GOAL:g}: {'ok' if ok_speed else 'not met'}); "
          f"including the superoperator construction: {ratio_cold:.0f}x")
    return 0 if ok_f else 1


if __name__ == "__main__":
    sys.exit(main())
