"""The design procedure of one Q_a pulse (``wahwah design``; the workflow's landscape_optimum rule).

At one bias point (the device's), gate time and angle: the Fig. S3 landscape max_phi P2b over
(A_m, f_m) with A_theta and beta calibrated at every point (:func:`wahwah.control.landscape.landscape`,
or the landscape rule's grid), the Wah-Wah optimum beside DRAG and Table S3's pulse
(:func:`wahwah.control.optima.optimum_row`); with ``optimal['robust_MHz']`` D > 0 also the robust
Wah-Wah pulse (least worst case over delta +- D, :func:`wahwah.control.optima.robust_optimum`);
with ``family='optimal'`` the sine-series optimal pulse from DRAG and the Wah-Wah optimum (and with
D > 0 the robust optimal pulse from the nominal one, the robust Wah-Wah pulse and DRAG), every pulse
quoted from its samples as played (:func:`wahwah.control.optimal.quality`). Units: MHz for f_m,
A_theta and delta (f = omega / 2pi), ns for times, rad/ns for amplitudes in ``pulses``.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, replace

import numpy as np
import pandas as pd

from wahwah.config.pulsetable import table_key
from wahwah.control.landscape import Panel, delta_offsets, grid_axes, landscape, make_panel
from wahwah.control.optima import optimum_row, robust_optimum
from wahwah.control.optimal import OptimalPulse, optimise, peak_MHz, played, quality, waveform_table
from wahwah.physics.device import Device
from wahwah.physics.pulses import MHZ_PER_RAD_NS, HeldSamples

FAMILIES = ("wahwah", "optimal")


@dataclass(frozen=True)
class OptimalDesign:
    """The optimal pulses of a design and every pulse they are compared with.

    ``runs``: ``optimal`` (and ``optimal robust``) :class:`wahwah.control.optimal.OptimalPulse`;
    ``pulses``: name -> (Shape or SineSeries, amplitude rad/ns) of DRAG, Wah-Wah, (Wah-Wah robust,)
    optimal (, optimal robust); ``as_played``: their :func:`quality` from the samples at the clock (with the
    worst case over delta +- robust_MHz and ``peak`` |Omega|/2pi in MHz); ``continuous``: that of the continuous
    envelope; ``seconds``: the optimisers' wall time.
    """

    runs: dict[str, OptimalPulse]
    pulses: dict[str, tuple]
    as_played: dict[str, dict]
    continuous: dict[str, dict]
    seconds: float

    @property
    def exported(self) -> str:
        """The pulse to export: the robust optimal one where designed, else the optimal one."""
        return next(reversed(self.runs))


@dataclass(frozen=True)
class Design:
    """The result of :func:`design`.

    ``row``: the optima table's row (results/tables/wahwah_optima.csv columns); ``paper``: Table S3's row of
    this pulse or None; ``robust``: the robust Wah-Wah point (:func:`robust_optimum`) or None, with
    ``robust_quality`` the continuous-envelope :func:`quality` of the nominal (``Wah-Wah``) and robust (``robust``)
    pulses over delta +- robust_MHz; ``seconds``: wall time of the landscape (0 where it was given), the optimiser
    and the robust optimiser.
    """

    keys: dict
    panel: Panel
    Am: np.ndarray
    fm_MHz: np.ndarray
    grid: dict
    paper: dict | None
    row: dict
    settings: dict  # {"landscape": ..., "optimal": ..., "rate_GSps": ...}
    robust: dict | None = None
    robust_offsets_MHz: np.ndarray | None = None
    robust_quality: dict | None = None
    optimal: OptimalDesign | None = None
    seconds: dict | None = None

    def drag(self) -> tuple:
        """(shape, amplitude rad/ns) of DRAG: the landscape's A_m = 0 column, A_theta and beta calibrated."""
        zero = int(np.argmin(np.abs(self.Am)))
        return (self.panel.shape(0.0, 0.0, self.row["beta_ns_drag"]),
                self.grid["A_theta_MHz"][zero, 0] / MHZ_PER_RAD_NS)

    def wahwah(self) -> tuple:
        """(shape, amplitude rad/ns) of the Wah-Wah optimum."""
        r = self.row
        return self.panel.shape(r["Am_opt"], r["fm_MHz_opt"], r["beta_ns_opt"]), r["A_theta_MHz_opt"] / MHZ_PER_RAD_NS

    def waveform(self) -> pd.DataFrame:
        """The exported optimal pulse's samples in the ``results/waveforms/`` columns (family 'optimal' only)."""
        best = self.optimal.runs[self.optimal.exported]
        return waveform_table(best, self.keys["bias_point"], self.keys["tg_ns"], self.keys["theta"])


def paper_pulse(pulses: dict, bias_point: int, tg_ns: float, theta: str) -> dict | None:
    """Table S3's Wah-Wah Q_a row (the config's ``pulses.table``) at (bias point, t_g, theta), or None."""
    return {table_key(r): r for r in pulses["table"]}.get((int(bias_point), float(tg_ns), "qa", "wahwah", theta))


def design(device: Device, tg_ns: float, theta: str, pulses: dict, numerics: dict, landscape_settings: dict,
           optimal: dict | None = None, family: str = "wahwah", grid: tuple | None = None, log=None) -> Design:
    """The design procedure (module docstring) at ``device``'s bias point, t_g = ``tg_ns`` and ``theta``.

    ``pulses``, ``numerics``, ``landscape_settings``, ``optimal``: the run config's sections (``optimal`` None:
    no robust or optimal pulse); ``grid``: (A_m, f_m, arrays) of a landscape already computed on this panel
    (the landscape rule's), else it is computed here; ``log``: a callable for the optimiser's progress.
    """
    if family not in FAMILIES:
        raise ValueError(f"family {family!r}; allowed: {FAMILIES}")
    if family == "optimal" and optimal is None:
        raise ValueError("family 'optimal' needs the optimal settings")
    keys = {"bias_point": device.bias_point, "tg_ns": float(tg_ns), "theta": theta}
    land = landscape_settings
    panel = make_panel(device, tg_ns, theta, pulses, numerics, land)
    seconds = {"landscape": 0.0, "optimum": 0.0, "robust": 0.0}
    start = time.perf_counter()
    if grid is None:
        Am, fm = grid_axes(land)
        arrays = landscape(panel, Am, fm)
        seconds["landscape"] = time.perf_counter() - start
    else:
        Am, fm, arrays = grid
    paper = paper_pulse(pulses, device.bias_point, tg_ns, theta)
    start = time.perf_counter()
    row = optimum_row(panel, keys, Am, fm, arrays, paper, land["optimiser_starts"], land["optimiser_max_evals"],
                      log=log)
    seconds["optimum"] = time.perf_counter() - start
    robust = offsets = robust_quality = None
    width = optimal["robust_MHz"] if optimal is not None else 0.0
    if width > 0:
        start = time.perf_counter()
        offsets = delta_offsets(width, optimal["robust_points"])
        robust = robust_optimum(panel, Am, fm, arrays, row, 1, land["optimiser_max_evals"], offsets, log=log)
        seconds["robust"] = time.perf_counter() - start
        pair = {"Wah-Wah": [row[f"{k}_opt"] for k in ("Am", "fm_MHz", "beta_ns", "A_theta_MHz")],
                "robust": [robust[k] for k in ("Am", "fm_MHz", "beta_ns", "A_theta_MHz")]}
        robust_quality = {name: quality(panel, panel.shape(am, f, beta), a / MHZ_PER_RAD_NS, None, width)
                          for name, (am, f, beta, a) in pair.items()}
    settings = {"landscape": land, "optimal": optimal, "rate_GSps": pulses.get("sample_rate_GSps")}
    result = Design(keys, panel, Am, fm, arrays, paper, row, settings, robust, offsets, robust_quality,
                    seconds=seconds)
    if family == "optimal":
        result = replace(result, optimal=_optimal_pulses(result, log))
    return result


def _optimal_pulses(d: Design, log=None) -> OptimalDesign:
    """The optimal pulse from DRAG and the Wah-Wah optimum, and with a robust design the robust optimal pulse from
    the nominal one, the robust Wah-Wah pulse and DRAG (no random starts); all quoted as played."""
    settings, rate, panel = d.settings["optimal"], d.settings["rate_GSps"], d.panel
    width = settings["robust_MHz"]
    seeds = {"DRAG": d.drag(), "Wah-Wah": d.wahwah()}
    start = time.perf_counter()
    runs = {"optimal": optimise(panel, {**settings, "robust_MHz": 0.0}, seeds, rate, log=log)}
    pulses = dict(seeds)
    if d.robust is not None:
        r = d.robust
        pulses["Wah-Wah robust"] = (panel.shape(r["Am"], r["fm_MHz"], r["beta_ns"]), r["A_theta_MHz"] / MHZ_PER_RAD_NS)
        runs["optimal robust"] = optimise(panel, {**settings, "random_starts": 0}, {
            "optimal": (runs["optimal"].pulse, 1.0), "Wah-Wah robust": pulses["Wah-Wah robust"],
            "DRAG": seeds["DRAG"]}, rate, log=log)
    elapsed = time.perf_counter() - start
    pulses.update({name: (best.pulse, 1.0) for name, best in runs.items()})
    waves = {name: played(p, a, rate)[0] for name, (p, a) in pulses.items()}
    as_played = {name: {**quality(panel, HeldSamples.from_waveform(w, rate), 1.0, rate, width), "peak": peak_MHz(w)}
                 for name, w in waves.items()}  # from the samples, as played
    continuous = {name: quality(panel, p, a) for name, (p, a) in pulses.items()}
    return OptimalDesign(runs, pulses, as_played, continuous, elapsed)
