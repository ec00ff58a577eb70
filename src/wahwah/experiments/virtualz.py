"""Virtual-Z calibration: the phase one carrier's pulses induce in the other transmon.

The paper's procedure: an echo on the spectator (pi/2, wait, pi, wait, pi/2, its own
calibrated DRAG pulses about x) with n = 0 ... N consecutive pulses of the driven
carrier about ``axis`` (each followed by a buffer t_b) at the start of the second wait; both waits last
N (t_g + t_b), so the echo refocuses the quasi-static detuning and the total time is fixed.
The final pi/2, at four phases, turns the spectator's phase into population differences:
phase = atan2(P1(+pi/2) - P1(-pi/2), P1(0) - P1(pi)) relative to n = 0, unwrapped. The
induced phase per pulse is the slope of a linear fit in n, in the sign convention of
Rz(alpha) = exp(-i alpha sigma_z / 2) on the spectator (a compensating virtual Z is -alpha).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pandas as pd

from wahwah.experiments.coherence import ground
from wahwah.physics.engine import GateSuperops, OpenSystem, Register, gate_superops
from wahwah.control.gateset import row_superops, select_gate

AXES = {"x": 0.0, "y": np.pi / 2}


def echo_phases(system: OpenSystem, spectator: str, half: GateSuperops, full: GateSuperops,
                driven: GateSuperops, n_max: int, buffer_ns: float, axis_rad: float) -> np.ndarray:
    """Spectator phase (rad, unwrapped, 0 at n = 0) for n = 0 ... n_max driven pulses."""
    wait = n_max * (driven.tg_ns + buffer_ns)
    phases = []
    for n in range(n_max + 1):
        p1 = []
        for readout in (0.0, np.pi / 2, np.pi, 1.5 * np.pi):
            reg = Register(system, {spectator: ground(system.levels)})
            reg.pulse(half).idle(wait).pulse(full)
            for _ in range(n):
                reg.pulse(driven, axis_rad).idle(buffer_ns)
            reg.idle(wait - n * (driven.tg_ns + buffer_ns)).pulse(half, readout)
            p1.append(np.real(reg.rho(spectator)[1, 1]))
        phases.append(np.arctan2(p1[1] - p1[3], p1[0] - p1[2]))
    phases = np.unwrap(np.array(phases))
    return phases - phases[0]


def phase_per_pulse(phases: np.ndarray) -> tuple[float, float]:
    """(slope in rad per pulse, rms residual in rad) of a straight-line fit in n."""
    n = np.arange(len(phases))
    coef = np.polyfit(n, phases, 1)
    return float(coef[0]), float(np.sqrt(np.mean((np.polyval(coef, n) - phases) ** 2)))


def with_coupling(system: OpenSystem, drive: str, transmon: str, lambda1: float) -> OpenSystem:
    """A copy of ``system`` whose ``drive`` couples to ``transmon`` with lambda_1 (ratio lambda_2/lambda_1 kept)."""
    dev = system.device
    old = list(dev.couplings[drive][transmon])
    couplings = {d: dict(c) for d, c in dev.couplings.items()}
    couplings[drive][transmon] = [lambda1 * x / old[0] for x in old]
    return replace(system, device=replace(dev, couplings=couplings), _idle_l0={})


# (spectator, driven, envelope, theta) -> phase the paper measured (deg per pulse); None: not quoted
PAPER_DEG = {("qb", "qa", "wahwah", "pi/2"): 8.2, ("qb", "qa", "wahwah", "pi"): 38.0,
             ("qa", "qb", "drag", "pi/2"): 2.5, ("qa", "qb", "drag", "pi"): 9.3,
             ("qb", "qa", "drag", "pi/2"): None, ("qb", "qa", "drag", "pi"): None}


class VirtualZRun:
    """The calibration at one bias point and gate time, gates from a gates table.

    ``gate(target, envelope, theta)`` gives the cached superoperators of a gates-table
    row with the run's parameters; pulses outside the table come as (shape, amplitude).
    """

    def __init__(self, system: OpenSystem, gates: pd.DataFrame, keys: dict, settings: dict, cache_dir=None):
        self.system, self.settings, self.cache_dir = system, settings, cache_dir
        self._row = lambda s, target, envelope, theta: row_superops(
            s, select_gate(gates, target=target, envelope=envelope, theta=theta, **keys), cache_dir)
        self._pulse = lambda s, shape, amp, carrier: gate_superops(s, shape, amp, carrier, cache_dir)

    def phases(self, system: OpenSystem, spectator: str, driven: GateSuperops, axis: str) -> np.ndarray:
        half = self._row(system, spectator, "drag", "pi/2")
        full = self._row(system, spectator, "drag", "pi")
        return echo_phases(system, spectator, half, full, driven, self.settings["n_max"],
                           self.settings["buffer_ns"], AXES[axis])

    def qa_phase_deg(self, lambda1: float, theta: str = "pi", axis: str = "x") -> float:
        """Q_a phase (deg) per Q_b DRAG pulse with the omega_01^b drive coupling lambda_1 to Q_a."""
        s = with_coupling(self.system, "qb", "qa", lambda1)
        return float(np.rad2deg(phase_per_pulse(self.phases(s, "qa", self._row(s, "qb", "drag", theta), axis))[0]))

    def run(self, optimised: dict | None = None, fitted: float | None = None
            ) -> tuple[pd.DataFrame, pd.DataFrame, pd.DataFrame, dict]:
        """(virtual_z table, phase-vs-n traces, Q_a phase vs coupling scan, coupling summary).

        ``fitted``: the inference stage's lambda_1 of the omega_01^b drive on Q_a (posterior mean; the
        stage that owns every fitted coupling), required when ``qb_drive_coupling_to_qa`` is ``fitted``.
        """
        cfg = self.settings
        derived = float(self.system.device.couplings["qb"]["qa"][0])
        scan_l = np.linspace(cfg["coupling_scan"]["min"], cfg["coupling_scan"]["max"], cfg["coupling_scan"]["points"])
        scan = pd.DataFrame({"lambda1_qb_drive_on_qa": scan_l, "theta": "pi",
                             "qa_phase_deg_per_pulse": [self.qa_phase_deg(l) for l in scan_l]})
        choice = cfg["qb_drive_coupling_to_qa"]
        if choice == "fitted" and fitted is None:
            raise ValueError("qb_drive_coupling_to_qa: fitted needs the inference stage's value")
        used = {"derived": derived, "fitted": fitted}.get(choice, choice)
        coupling = {"derived": derived, "fitted": np.nan if fitted is None else float(fitted), "used": float(used),
                    "choice": choice, "fitted_by": "inference (results/inference/posterior.json)",
                    "lambda2_over_lambda1": float(
                        self.system.device.couplings["qb"]["qa"][1] / derived)}
        with_used = with_coupling(self.system, "qb", "qa", float(used))
        cases = [(spec, drv, env, th, "paper" if cfg.get("pulse_parameters", "paper") == "paper" else "calibrated", None)
                 for (spec, drv, env, th) in PAPER_DEG]
        for th, (shape, amp) in (optimised or {}).items():
            cases.append(("qb", "qa", "wahwah", th, "optimised", (shape, amp)))
        rows, traces = [], []
        for spec, drv, env, th, params, pulse in cases:
            system = with_used if spec == "qa" else self.system
            gate = self._pulse(system, *pulse, drv) if pulse else self._row(system, drv, env, th)
            per_axis = {}
            for axis in cfg["axes"]:
                ph = self.phases(system, spec, gate, axis)
                per_axis[axis] = phase_per_pulse(ph)
                traces.append(pd.DataFrame({"spectator": spec, "driven": drv, "envelope": env, "theta": th,
                                            "parameters": params, "axis": axis, "n": np.arange(len(ph)),
                                            "phase_deg": np.rad2deg(ph)}))
            slopes = [np.rad2deg(v[0]) for v in per_axis.values()]
            paper = PAPER_DEG.get((spec, drv, env, th))
            rows.append({"spectator": spec, "driven": drv, "envelope": env, "theta": th, "parameters": params,
                         "phase_deg_per_pulse": float(np.mean(slopes)),
                         "paper_deg_per_pulse": np.nan if paper is None else paper,
                         **{f"phase_{a}_deg_per_pulse": np.rad2deg(v[0]) for a, v in per_axis.items()},
                         "axis_spread_deg": float(np.ptp(slopes)),
                         "linear_fit_rms_deg": float(max(np.rad2deg(v[1]) for v in per_axis.values())),
                         "lambda1_qb_drive_on_qa": float(system.device.couplings["qb"]["qa"][0])})
        return pd.DataFrame(rows), pd.concat(traces, ignore_index=True), scan, coupling


def rb_phase_table(run: VirtualZRun, system: OpenSystem, pulses: list, superops: dict, own: dict,
                   axis: str = "x") -> pd.DataFrame:
    """Induced spectator phase (rad per pulse) of every RB pulse, and the phase each leaves on its own
    transmon (``own``, the gate's virtual Z). ``pulses``: control.gateset.Pulse; ``superops[i]`` their
    GateSuperops; ``system`` carries the coupling of the omega_01^b drive to Q_a used by RB."""
    rows = []
    for i, p in enumerate(pulses):
        spectator = "qb" if p.carrier == "qa" else "qa"
        alpha, rms = phase_per_pulse(run.phases(system, spectator, superops[i], axis))
        rows.append({"tg_ns": p.shape.tg_ns, "carrier": p.carrier, "envelope": p.envelope,
                     "parameters": p.parameters, "theta": p.theta, "spectator": spectator,
                     "spectator_phase_rad": alpha, "spectator_phase_deg": np.rad2deg(alpha),
                     "linear_fit_rms_deg": np.rad2deg(rms), "own_phase_rad": own[i]})
    return pd.DataFrame(rows)
