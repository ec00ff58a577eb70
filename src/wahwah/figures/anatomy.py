"""Figure ``alt_drag_anatomy``: the parts of Q_b's error per step in alternating RB with Q_a DRAG pulses.

(a) Leaked Q_b population per Q_a pulse in Fig. 2's train against the relative phase phi, pi and pi/2
pulses, Q_b's qubit states averaged; the paper's phases marked, the phase averages dashed. (b) One Q_a
pulse of each kind: leakage averaged over Q_b's states and the return from |2_b>. (c) The exact EPS under
each virtual-Z compensation of the Q_a pulses. (d) The exact EPS split into its parts. (e) Per-sequence
fidelities of the RB stage's sequences, their mean and the exact expected decay, the worst and best
sequence. (f) Each sequence's score against its leaked population; the crossed design's variance shares.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from wahwah.figures.style import panel_letter

THETA_LABEL = {"pi": r"$\pi$", "pi/2": r"$\pi/2$"}
THETA_COLOR = {"pi": "#d62728", "pi/2": "#1f77b4"}
SCHEMES = {"none": "none", "echo": "echo-\ncalibrated", "exact_closed": "exact\nclosed-system",
           "best_constant": "best\nconstant"}
PARTS = {"decoherence": ("decoherence", "#7f7f7f"), "induced_phase": ("induced phase", "#ff7f0e"),
         "leakage": ("leakage", "#d62728"), "remainder": (r"$Q_b$ pulses, rest", "#2ca02c")}


def _value(t: pd.DataFrame, part: str, quantity: str, **match) -> float:
    sel = (t.part == part) & (t.quantity == quantity)
    for k, v in match.items():
        sel &= t[k].astype(str) == str(v)
    return float(t[sel].value.iloc[0])


def frame(table: pd.DataFrame, curves: pd.DataFrame) -> pd.DataFrame:
    """Tidy rows of every plotted value: panel, series, x, y (units in the series' quantity)."""
    t = table
    out = []
    scan = t[(t.part == "fig2_train") & (t.quantity == "P2_per_pulse") & (t.state == "qubit_average")]
    out += [{"panel": "a", "series": f"P2 per pulse, {r.theta}", "x": r.phase_deg, "y": r.value} for r in scan.itertuples()]
    for th in THETA_LABEL:
        out += [{"panel": "a", "series": f"paper's phase, {th}",
                 "x": _value(t, "fig2_train", "paper_phase", theta=th, state="qubit_average"),
                 "y": _value(t, "fig2_train", "P2_per_pulse_at_paper_phase", theta=th, state="qubit_average")},
                {"panel": "a", "series": f"phase mean, {th}", "x": np.nan,
                 "y": _value(t, "fig2_train", "P2_per_pulse_phase_mean", theta=th, state="qubit_average")}]
    pulse = t[t.part == "pulse"]
    for i, r in enumerate(pulse[pulse.quantity.isin(["L1", "return_from_2"])].itertuples()):
        out.append({"panel": "b", "series": r.quantity, "x": f"{r.theta} {r.axis}{'+' if int(r.sign) > 0 else '-'}",
                    "y": r.value})
    out += [{"panel": "c", "series": "eps_exact", "x": s, "y": _value(t, "compensation", "eps_exact", variant=s)}
            for s in SCHEMES]
    out += [{"panel": "d", "series": p, "x": "split", "y": _value(t, "split", f"eps_{p}")} for p in PARTS]
    for r in curves.itertuples():
        out.append({"panel": "e", "series": r.curve if r.curve != "sequence" else f"sequence {r.sequence}",
                    "x": r.n_pi2, "y": r.fidelity})
    seq = t[(t.part == "sequences") & t.sequence.notna()]
    for q in ("score", "mean_P2"):
        out += [{"panel": "f", "series": q, "x": int(r.sequence), "y": r.value} for r in seq[seq.quantity == q].itertuples()]
    out += [{"panel": "f", "series": q, "x": np.nan, "y": _value(t, "crossed", q)}
            for q in ("share_qa_sequence", "share_qb_sequence", "share_pairing")]
    return pd.DataFrame(out)


def plot(table: pd.DataFrame, curves: pd.DataFrame):
    t = table
    fig, axes = plt.subplots(3, 2, figsize=(8.2, 10.0))
    (a, b), (c, d), (e, f) = axes

    for th in THETA_LABEL:
        scan = t[(t.part == "fig2_train") & (t.quantity == "P2_per_pulse") & (t.state == "qubit_average")
                 & (t.theta == th)].sort_values("phase_deg")
        col = THETA_COLOR[th]
        a.plot(scan.phase_deg, scan.value, "-", color=col, label=f"{THETA_LABEL[th]} pulses")
        mean = _value(t, "fig2_train", "P2_per_pulse_phase_mean", theta=th, state="qubit_average")
        a.axhline(mean, color=col, ls="--", lw=0.8, label=f"{THETA_LABEL[th]}, mean over $\\phi$")
        a.plot(_value(t, "fig2_train", "paper_phase", theta=th, state="qubit_average"),
               _value(t, "fig2_train", "P2_per_pulse_at_paper_phase", theta=th, state="qubit_average"), "o",
               color=col, ms=5, label=f"{THETA_LABEL[th]}, the paper's $\\phi$")
    n_pulses = int(_value(t, "fig2_train", "n_pulses", theta="pi", state="qubit_average"))
    a.set(xlabel=r"relative phase $\phi$ (deg)", ylabel=r"$P_{2b}$ per pulse", xlim=(0, 360), xticks=range(0, 361, 90))
    a.set_title(f"Fig. 2's train: {n_pulses} $Q_a$ DRAG pulses, phases $\\phi$, $2\\phi$, ...", fontsize=8)
    a.legend(frameon=False, fontsize=6.5, loc="upper left")
    a.set_ylim(0, 1.45 * a.get_ylim()[1])

    pulse = t[t.part == "pulse"]
    kinds = pulse[pulse.quantity == "L1"][["theta", "axis", "sign"]].drop_duplicates()
    x = np.arange(len(kinds))
    for off, (q, label, col) in zip((-0.2, 0.2), (("L1", r"leakage $L_1$ ($Q_b$ states averaged)", "#d62728"),
                                                 ("return_from_2", r"return from $|2_b\rangle$", "#9467bd"))):
        vals = [_value(t, "pulse", q, theta=k.theta, axis=k.axis, sign=k.sign) for k in kinds.itertuples()]
        b.bar(x + off, vals, width=0.4, color=col, label=label)
    b.set_xticks(x, [f"{THETA_LABEL[k.theta]}\n${'+' if int(k.sign) > 0 else '-'}{k.axis}$" for k in kinds.itertuples()])
    b.set(ylabel="population per pulse", xlabel=r"$Q_a$ DRAG pulse (angle, axis)")
    b.set_ylim(0, 1.4 * b.get_ylim()[1])
    b.legend(frameon=False, fontsize=6.5, loc="upper left")

    eps = [_value(t, "compensation", "eps_exact", variant=s) for s in SCHEMES]
    c.bar(range(len(SCHEMES)), eps, color=["0.6", "#1f77b4", "#2ca02c", "#ff7f0e"])
    for i, s in enumerate(SCHEMES):
        api = _value(t, "compensation", "alpha_pi", variant=s)
        ahalf = _value(t, "compensation", "alpha_pi/2", variant=s)
        c.text(i, eps[i], f"{100 * eps[i]:.2f} %\n{api:.1f}°, {ahalf:.1f}°", ha="center", va="bottom", fontsize=6)
    c.set_xticks(range(len(SCHEMES)), list(SCHEMES.values()), fontsize=7)
    c.set(ylabel=r"exact EPS $(1-|\lambda_{dep}|)/2$", xlabel=r"virtual Z of the $Q_a$ pulses on $Q_b$ ($\pi$, $\pi/2$)")
    c.set_ylim(0, 1.3 * max(eps))

    left = 0.0
    for p, (label, col) in PARTS.items():
        v = _value(t, "split", f"eps_{p}")
        d.barh(0, v, left=left, color=col, label=f"{label}: {100 * v:.2f} %")
        left += v
    total = _value(t, "split", "eps_total")
    d.axvline(total, color="k", lw=0.8, label=f"total: {100 * total:.2f} %")
    d.set(xlabel="exact EPS (each part removed in turn)", yticks=[], xlim=(0, 1.15 * total), ylim=(-0.6, 1.6))
    d.legend(frameon=False, fontsize=6.5, loc="upper left", ncol=2)

    seqs = curves[curves.curve == "sequence"]
    seq = t[(t.part == "sequences") & t.sequence.notna()]
    score = seq[seq.quantity == "score"].set_index("sequence").value
    worst, best = int(score.idxmin()), int(score.idxmax())
    for i, (s, g) in enumerate(seqs.groupby("sequence")):
        e.plot(g.n_pi2, g.fidelity, "-", color="0.75", lw=0.5, label="single sequences" if i == 0 else None)
    for s, col, label in ((worst, "#d62728", "worst sequence"), (best, "#2ca02c", "best sequence")):
        g = seqs[seqs.sequence == s]
        e.plot(g.n_pi2, g.fidelity, "-", color=col, lw=1.0, label=label)
    mean = curves[curves.curve == "mean"]
    e.plot(mean.n_pi2, mean.fidelity, "k-", lw=1.4, label=f"mean of {seqs.sequence.nunique()}")
    ex = curves[curves.curve == "exact"]
    if len(ex):
        e.plot(ex.n_pi2, ex.fidelity, "--", color="#1f77b4", lw=1.2, label="exact expected decay")
    k = int(_value(t, "sequences", "score_n_max"))
    e.axvspan(0, k, color="#ffdd99", alpha=0.3, lw=0, label="score window")
    e.set(xlabel=r"number of $\pi/2$ pulses $N_{\pi/2}$", ylabel=r"$Q_b$ fidelity $\mathcal{F}$", ylim=(0, 1.35))
    e.legend(frameon=False, fontsize=6.5, loc="upper right", ncol=2)

    p2 = seq[seq.quantity == "mean_P2"].set_index("sequence").value
    r = _value(t, "sequences", "corr_score_mean_P2")
    f.plot(p2.loc[score.index], score, "o", color="#9467bd", ms=4, label=f"one sequence (Pearson $r$ = {r:.2f})")
    shares = [_value(t, "crossed", q) for q in ("share_qa_sequence", "share_qb_sequence", "share_pairing")]
    n_a, n_b = int(_value(t, "crossed", "qa_sequences")), int(_value(t, "crossed", "qb_sequences"))
    f.legend(frameon=False, fontsize=6.5, loc="upper right",
             title=(f"variance of the score, {n_a} x {n_b} crossed sequences:\n$Q_a$ sequence {100 * shares[0]:.0f} %, "
                    f"$Q_b$ sequence {100 * shares[1]:.0f} %, pairing {100 * shares[2]:.0f} %"), title_fontsize=6.5)
    f.set(xlabel=r"mean leaked population $P_{2b}$ over the score window",
          ylabel=r"score: mean $\mathcal{F}$ over the window")
    lo, hi = score.min(), score.max()
    f.set_ylim(lo - 0.05 * (hi - lo), hi + 0.6 * (hi - lo))

    for ax, letter in zip(axes.ravel(), "abcdef"):
        panel_letter(ax, letter)
    key = t.iloc[0]
    fig.suptitle(f"$Q_b$ in alternating RB with $Q_a$ DRAG pulses: $t_g$ = {key.tg_ns:g} ns, $t_s$ = {key.ts_ns:g} ns, "
                 f"{key.pauli_set} Pauli set", fontsize=9)
    fig.tight_layout()
    return fig
