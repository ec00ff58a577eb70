"""Shared figure style, the mechanical layout rules every figure obeys, and atomic saving of PDF + PNG.

:func:`layout_problems` checks a drawn figure: no text overlaps other text, every labelled
artist is in a legend and every marker style is explained by a legend entry, axis labels
carry a unit (or are dimensionless by :data:`UNITLESS`), and no legend covers a marked data
point. :func:`save` writes the problems it finds into the PNG (text chunk ``wahwah:layout``)
so a test can read them from any build.
"""

from __future__ import annotations

import json
import re
import warnings
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PathCollection  # noqa: E402
from matplotlib.legend import Legend  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.text import Text  # noqa: E402

from wahwah.io import atomic_path  # noqa: E402

COLORS = {"0": "#1f77b4", "1": "#d62728", "2": "#2ca02c", "3": "#9467bd"}
ENVELOPE_STYLE = {"drag": {"ls": "--", "label": "DRAG"}, "wahwah": {"ls": "-", "label": "Wah-Wah"}}
QUADRATURE_COLORS = {"I": "#1f77b4", "Q": "#ff7f0e"}

plt.rcParams.update({
    "figure.dpi": 150, "savefig.dpi": 200, "font.size": 9, "axes.labelsize": 9,
    "legend.fontsize": 8, "axes.spines.top": False, "axes.spines.right": False,
    "pdf.fonttype": 42,
})


# no creation date or software version in the files: the same data give the same bytes
REPRODUCIBLE_METADATA = {"pdf": {"CreationDate": None, "Producer": None, "Creator": None},
                         "png": {"Software": None}}


LAYOUT_KEY = "wahwah:layout"
# an axis label without a "(unit)" or "[unit]" must name a dimensionless quantity: one of these patterns
UNITLESS = [r"fidelit", r"F_", r"\\mathcal\{F\}", r"F_\\mathrm", r"P_", r"P\^", r"population", r"number", r"N_",
            r"A_m", r"\$A\$", r"R_\{pq\}", r"uncertaint", r"repeats", r"\\beta", r"\\lambda", r"ratio", r"log",
            r"density", r"shortfall", r"leakage", r"pull", r"parameter", r"signal", r"envelope", r"\$n\$",
            r"deviation", r"EPS", r"least squares", r"exact process", r"1 - F",
            r"transmon$"]  # the last: a categorical axis of transmons


# code names of model parameters and variants -> typeset symbols and words (axes, legends, tick labels)
SYMBOLS = {
    "lambda1_b": r"$\lambda_1^b$", "lambda2_b": r"$\lambda_2^b$", "lambda1_a": r"$\lambda_1^a$",
    "lambda2_a": r"$\lambda_2^a$", "lambda1_qb_drive_on_qa": r"$\lambda_1$ of the $\omega_{01}^b$ drive on $Q_a$",
    "lambda2_qb_drive_on_qb": r"$\lambda_2$ of the $\omega_{01}^b$ drive on $Q_b$",
    "delta_offset_MHz": r"offset of $\delta/2\pi$", "drag": "DRAG", "wahwah": "Wah-Wah",
    "paper": "Table S3", "optimised": "optimised", "standard": "paper's fit", "leakage": "leakage fit",
    "standard_spam": "paper's fit, SPAM-corrected", "leakage_spam": "leakage fit, SPAM-corrected",
}


def typeset(name: str) -> str:
    """The typeset symbol or words of a code name (:data:`SYMBOLS`; otherwise underscores become spaces)."""
    return SYMBOLS.get(name, name.replace("_", " "))


def fill_key(filled: str, open_: str, marker: str = "o", color: str = "0.3") -> list[Line2D]:
    """Legend proxies that explain filled against open markers (any marker shape of the figure)."""
    return [Line2D([], [], ls="none", marker=marker, color=color, ms=4, label=filled),
            Line2D([], [], ls="none", marker=marker, color=color, mfc="white", ms=4, label=open_)]


def annotate_apart(ax, items, fontsize: float = 6, **kw) -> None:
    """Label points ``items`` = [(text, (x, y)), ...], each at the first offset where it overlaps no earlier label."""
    renderer = ax.figure.canvas.get_renderer()
    placed = []
    offsets = [((4, 3), "left", "bottom"), ((4, -3), "left", "top"), ((-4, 3), "right", "bottom"),
               ((-4, -3), "right", "top"), ((4, 10), "left", "bottom"), ((4, -10), "left", "top")]
    for text, xy in items:
        for off, ha, va in offsets:
            t = ax.annotate(text, xy, xytext=off, textcoords="offset points", fontsize=fontsize, ha=ha, va=va, **kw)
            box = t.get_window_extent(renderer)
            if not any(_overlap(box, other) for other in placed):
                break
            t.remove()
        else:
            t = ax.annotate(text, xy, xytext=offsets[0][0], textcoords="offset points", fontsize=fontsize, **kw)
            box = t.get_window_extent(renderer)
        placed.append(box)


def panel_letter(ax, letter: str, **kw) -> None:
    """The paper's panel letter "(a)" at the top left, outside the axes."""
    ax.text(-0.02, 1.02, f"({letter})", transform=ax.transAxes, ha="right", va="bottom", fontsize=10,
            fontweight="bold", **kw)


def _texts(fig) -> list[tuple[str, Text]]:
    """(owner, text) of every visible, non-empty text outside legends, tick labels in view only."""
    out = [("figure", t) for t in fig.texts]
    for ax in fig.axes:
        if not ax.get_visible():
            continue
        name = f"axes {fig.axes.index(ax)}"
        out += [(name, t) for t in (ax.title, ax._left_title, ax._right_title, ax.xaxis.label, ax.yaxis.label)]
        out += [(name, t) for t in ax.texts]
        for axis, lim in ((ax.xaxis, ax.get_xbound()), (ax.yaxis, ax.get_ybound())):
            scale = axis.get_transform()  # compare in the axis' scale (log axes: decades)
            lo, hi = sorted(scale.transform(np.asarray(lim, float)))
            span = 1e-9 * (hi - lo)
            for tick in axis.get_major_ticks() + axis.get_minor_ticks():
                loc = tick.get_loc()
                if loc is None:
                    continue
                where = float(scale.transform(np.array([loc], float))[0])
                if not (np.isfinite(where) and lo - span <= where <= hi + span):
                    continue
                out += [(name, t) for t in (tick.label1, tick.label2) if t.get_visible()]
    return [(o, t) for o, t in out if t.get_visible() and t.get_text().strip()]


def _legends(fig) -> list[Legend]:
    return [ax.get_legend() for ax in fig.axes if ax.get_legend() is not None] + list(fig.legends)


def _overlap(a, b, tol: float = 1.0) -> bool:
    """Whether two display bboxes overlap by more than ``tol`` pixels in both directions."""
    return min(a.x1, b.x1) - max(a.x0, b.x0) > tol and min(a.y1, b.y1) - max(a.y0, b.y0) > tol


def _marker_key(line: Line2D) -> tuple[str, bool] | None:
    marker = line.get_marker()
    if marker in (None, "", "None", " ", ",", "_", "|") or not line.get_visible():
        return None
    face = line.get_markerfacecolor()
    return str(marker), isinstance(face, str) and face.lower() in ("none", "white", "w", "#ffffff")


def _marked_points(ax) -> np.ndarray:
    """Display coordinates of every marker drawn in ``ax`` (lines with markers and scatter collections)."""
    pts = []
    for line in ax.get_lines():
        if _marker_key(line) is not None:
            xy = np.column_stack(line.get_data()).astype(float)
            pts.append(line.get_transform().transform(xy[np.isfinite(xy).all(axis=1)]))
    for coll in ax.collections:
        if isinstance(coll, PathCollection) and coll.get_visible() and len(coll.get_offsets()):
            pts.append(coll.get_offset_transform().transform(np.asarray(coll.get_offsets(), float)))
    pts = [p for p in pts if len(p)]
    if not pts:
        return np.empty((0, 2))
    pts = np.vstack(pts)
    box = ax.get_window_extent()
    inside = (pts[:, 0] >= box.x0) & (pts[:, 0] <= box.x1) & (pts[:, 1] >= box.y0) & (pts[:, 1] <= box.y1)
    return pts[inside]


def layout_problems(fig) -> list[str]:
    """The mechanical layout rules a drawn figure breaks (empty when it obeys them all); draws the figure."""
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    problems = []
    texts = _texts(fig)
    boxes = [t.get_window_extent(renderer) for _, t in texts]
    legends = _legends(fig)
    legend_boxes = [lg.get_window_extent(renderer) for lg in legends]
    for i in range(len(texts)):
        for j in range(i + 1, len(texts)):
            if _overlap(boxes[i], boxes[j]):
                problems.append(f"text overlap: {texts[i][1].get_text()!r} and {texts[j][1].get_text()!r}")
        for lg, box in zip(legends, legend_boxes):
            if _overlap(boxes[i], box):
                problems.append(f"text {texts[i][1].get_text()!r} overlaps a legend")
    for i in range(len(legends)):
        for j in range(i + 1, len(legends)):
            if _overlap(legend_boxes[i], legend_boxes[j]):
                problems.append("two legends overlap")
    shown = {t.get_text() for lg in legends for t in lg.get_texts()}
    keys = {_marker_key(h) for lg in legends for h in lg.findobj(Line2D)} - {None}
    shapes, fills = {k[0] for k in keys}, {k[1] for k in keys}
    for ax in fig.axes:
        if not ax.get_visible():
            continue
        handles, labels = ax.get_legend_handles_labels()
        for label in labels:
            if label not in shown:
                problems.append(f"label {label!r} is in no legend")
        for line in ax.get_lines():
            key = _marker_key(line)
            # a marker is explained by its own entry, or by an entry of its shape and a key of its fill
            if key is not None and len(line.get_xdata()) and key not in keys and not (
                    key[0] in shapes and key[1] in fills):
                problems.append(f"marker {key[0]!r} ({'open' if key[1] else 'filled'}) is explained by no legend")
        for label in (ax.xaxis.label, ax.yaxis.label):
            text = label.get_text()
            if label.get_visible() and text.strip() and not _has_unit(text):
                problems.append(f"axis label {text!r} has no unit")
        points = _marked_points(ax)
        for lg, box in zip(legends, legend_boxes):
            if len(points) and ((points[:, 0] >= box.x0) & (points[:, 0] <= box.x1)
                                & (points[:, 1] >= box.y0) & (points[:, 1] <= box.y1)).any():
                problems.append(f"a legend covers data points of axes {fig.axes.index(ax)}")
    return list(dict.fromkeys(problems))


def _has_unit(text: str) -> bool:
    return bool(re.search(r"\([^()]*\)\s*$|\[[^\[\]]*\]", text.strip())) or any(
        re.search(p, text) for p in UNITLESS)


def freeze_layout(fig, grid: float = 1e-6) -> None:
    """Fix a drawn figure's axes where its layout engine put them, snapped to ``grid`` (figure fraction).

    Constrained layout's solver (kiwisolver) orders its variables by memory address, so the same figure
    lands at positions that differ from process to process in the 13th digit, and a PDF (ten decimals)
    differs in bytes. Snapping to 1e-6 (a thousandth of a pixel) and switching the engine off makes
    the files a function of the data alone.
    """
    for ax in fig.axes:
        box = ax.get_position(original=True)
        ax.set_position(np.round(np.array(box.bounds) / grid) * grid)
    fig.set_layout_engine("none")


def save(fig, pdf: str | Path, png: str | Path) -> None:
    """Write a figure as PDF and PNG, each atomically, without timestamps, and close it.

    The figure's :func:`layout_problems` are warned about and kept in the PNG's text chunk
    ``wahwah:layout`` (a JSON list; empty when the figure obeys the rules).
    """
    problems = layout_problems(fig)
    for problem in problems:
        warnings.warn(f"{Path(png).name}: {problem}", stacklevel=2)
    freeze_layout(fig)
    metadata = {"pdf": REPRODUCIBLE_METADATA["pdf"],
                "png": {**REPRODUCIBLE_METADATA["png"], LAYOUT_KEY: json.dumps(problems)}}
    for path in (pdf, png):
        fmt = Path(path).suffix[1:]
        with atomic_path(path) as tmp:
            fig.savefig(tmp, format=fmt, bbox_inches="tight", metadata=metadata[fmt])
    plt.close(fig)


def saved_problems(png: str | Path) -> list[str] | None:
    """The layout problems :func:`save` recorded in a PNG (None for a PNG written otherwise)."""
    from PIL import Image

    with Image.open(png) as image:
        text = image.info.get(LAYOUT_KEY)
    return None if text is None else json.loads(text)
