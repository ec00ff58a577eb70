"""The HTML report's scorecard: every number the paper quotes beside the simulated one, judged.

:func:`judge` adds to each scorecard row how it compares with the paper and whether that is
within tolerance; :func:`scorecard_html` renders the judged table as one self-contained HTML
page (inline CSS, no scripts). Both are pure functions of the scorecard frame
(``results/tables/scorecard.csv``: quantity, paper_value, simulated_value, unit, source and an
optional consumed_by_fit).

The rule (stated once here, repeated on the page by :func:`tolerance_rule_html`):

* **Interval** -- where the paper quotes an interval for the value, the row agrees when the
  simulated value lies inside it, widened by the simulated value's own half-width where the
  scorecard gives one. Intervals come from (in this order) optional ``paper_low`` /
  ``paper_high`` columns; a following row ``... its 95 % half-width`` (the paper's half-width
  in its paper_value, the simulation's in its simulated_value); the source text
  ``(x +- y)`` (half-width y); the source text ``a-b %`` (the range a % to b %, for unit 1).
  The comparison shown is the difference simulated - paper.
* **Difference** -- where the paper value is 0, the quantity is an intercept, or paper and
  simulated values have opposite signs, a ratio means nothing: the comparison is the
  difference. A paper 0 is read as "vanishes on the figure's scale": the row agrees when
  |simulated| <= :data:`ZERO_TOLERANCE` of its unit (0.01 for dimensionless populations and
  probabilities; no other unit is judged). Opposite signs disagree. An intercept without a
  quoted interval is not judged (it sits near 0 by nature).
* **Ratio** -- otherwise the comparison is simulated / paper, and the row agrees when the
  ratio lies within a factor :data:`RATIO_TOLERANCE` = 1.5 of 1.
* Rows without a paper value are "simulated only"; rows with ``consumed_by_fit`` are
  "consumed by fit (not a prediction)": compared, but never counted as agreement. A
  ``... its 95 % half-width`` row that serves as the interval of the row above is not judged.
"""

from __future__ import annotations

import html
import math
import re

import pandas as pd

RATIO_TOLERANCE = 1.5
ZERO_TOLERANCE = {"1": 0.01}  # unit -> largest |simulated| that still "vanishes" where the paper says 0

AGREES, DISAGREES, CONSUMED, SIMULATED_ONLY, NOT_JUDGED, MISSING = (
    "agrees", "disagrees", "consumed by fit", "simulated only", "not judged", "no simulated value")
STATUS_ORDER = [DISAGREES, MISSING, AGREES, CONSUMED, NOT_JUDGED, SIMULATED_ONLY]
STATUS_TEXT = {AGREES: "agrees", DISAGREES: "beyond tolerance", CONSUMED: "consumed by fit (not a prediction)",
               SIMULATED_ONLY: "simulated only (no paper value)", NOT_JUDGED: "not judged",
               MISSING: "no simulated value"}
JUDGED_COLUMNS = ["comparison_kind", "comparison", "tolerance", "status", "note"]

_HALF_WIDTH_ROW = re.compile(r"^\s*(\.\.\.|…)\s*its\b.*half-width", re.IGNORECASE)
_PLUS_MINUS = re.compile(r"\(\s*[-+]?\d*\.?\d+(?:e[-+]?\d+)?\s*(?:\+-|\+/-|±)\s*(\d*\.?\d+(?:e[-+]?\d+)?)\s*\)",
                         re.IGNORECASE)
_PERCENT_RANGE = re.compile(r"(\d*\.?\d+)\s*(?:-|–|to)\s*(\d*\.?\d+)\s*%")


def _number(x) -> float:
    try:
        return float(x)
    except (TypeError, ValueError):
        return math.nan


def _text(x) -> str:
    return "" if x is None or (isinstance(x, float) and math.isnan(x)) else str(x).strip()


def paper_intervals(frame: pd.DataFrame) -> pd.DataFrame:
    """Per row the paper's interval (low, high) and the simulation's half-width, NaN where none is given."""
    out = pd.DataFrame({"paper_low": math.nan, "paper_high": math.nan, "simulated_half_width": 0.0},
                       index=frame.index)
    rows = list(frame.index)
    for pos, i in enumerate(rows):
        r = frame.loc[i]
        paper = _number(r.get("paper_value"))
        if math.isnan(paper):
            continue
        low, high = _number(r.get("paper_low")), _number(r.get("paper_high"))
        if not (math.isnan(low) or math.isnan(high)):
            out.loc[i, ["paper_low", "paper_high"]] = [low, high]
            continue
        nxt = frame.loc[rows[pos + 1]] if pos + 1 < len(rows) else None
        if nxt is not None and _HALF_WIDTH_ROW.match(_text(nxt.get("quantity"))):
            hw = _number(nxt.get("paper_value"))
            if not math.isnan(hw):
                out.loc[i, ["paper_low", "paper_high"]] = [paper - hw, paper + hw]
                sim_hw = _number(nxt.get("simulated_value"))
                out.loc[i, "simulated_half_width"] = 0.0 if math.isnan(sim_hw) else abs(sim_hw)
                continue
        source = _text(r.get("source"))
        if m := _PLUS_MINUS.search(source):
            hw = float(m.group(1))
            out.loc[i, ["paper_low", "paper_high"]] = [paper - hw, paper + hw]
        elif (m := _PERCENT_RANGE.search(source)) and _text(r.get("unit")) in ("1", "%"):
            scale = 0.01 if _text(r.get("unit")) == "1" else 1.0
            a, b = sorted((float(m.group(1)) * scale, float(m.group(2)) * scale))
            if a <= paper <= b:  # the range must be about this value
                out.loc[i, ["paper_low", "paper_high"]] = [a, b]
    return out


def fmt(x, signed: bool = False) -> str:
    """A number for the table: 4 significant digits, an en dash for a missing one."""
    x = _number(x)
    if math.isnan(x):
        return "–"
    return f"{x:+.3g}" if signed else f"{x:.4g}"


def judge_row(quantity: str, paper: float, simulated: float, unit: str, consumed: str = "",
              interval: tuple[float, float] | None = None, simulated_half_width: float = 0.0,
              ratio_tolerance: float = RATIO_TOLERANCE, zero_tolerance: dict | None = None) -> dict:
    """Comparison, tolerance and status of one scorecard row (see the module docstring)."""
    paper, simulated = _number(paper), _number(simulated)
    consumed = _text(consumed)
    zero_tolerance = ZERO_TOLERANCE if zero_tolerance is None else zero_tolerance
    res = {"comparison_kind": "", "comparison": "", "tolerance": "", "status": "", "note": ""}
    if math.isnan(paper):
        res["status"] = SIMULATED_ONLY
    elif math.isnan(simulated):
        res["status"] = MISSING
    elif interval is not None and not any(math.isnan(v) for v in interval):
        low, high = interval
        res.update(comparison_kind="difference", comparison=f"Δ = {fmt(simulated - paper, signed=True)}")
        res["tolerance"] = f"paper interval [{fmt(low)}, {fmt(high)}]" + (
            f" ± simulated {fmt(simulated_half_width)}" if simulated_half_width > 0 else "")
        ok = low - simulated_half_width <= simulated <= high + simulated_half_width
        res["status"] = AGREES if ok else DISAGREES
    elif paper == 0 or "intercept" in quantity.lower() or paper * simulated < 0:
        res.update(comparison_kind="difference", comparison=f"Δ = {fmt(simulated - paper, signed=True)}")
        if "intercept" in quantity.lower():  # near 0 by nature: only an interval judges it
            res.update(status=NOT_JUDGED, note="an intercept without a quoted interval")
        elif paper == 0:
            if unit in zero_tolerance:
                tol = zero_tolerance[unit]
                res["tolerance"] = f"|Δ| ≤ {fmt(tol)}"
                res["status"] = AGREES if abs(simulated) <= tol else DISAGREES
            else:
                res.update(status=NOT_JUDGED, note=f"no tolerance for a paper value of 0 in unit {unit!r}")
        else:
            res.update(tolerance="the paper's sign", status=DISAGREES, note="sign differs from the paper's")
    else:
        ratio = simulated / paper
        res.update(comparison_kind="ratio", comparison=f"× {ratio:.4g}",
                   tolerance=f"factor {ratio_tolerance:g}")
        res["status"] = AGREES if 1 / ratio_tolerance <= ratio <= ratio_tolerance else DISAGREES
    if consumed:
        res["note"] = "; ".join(filter(None, [f"consumed by fit (not a prediction): {consumed}", res["note"]]))
        if res["status"] in (AGREES, DISAGREES, NOT_JUDGED):
            res["status"] = CONSUMED
    return res


def judge(frame: pd.DataFrame, ratio_tolerance: float = RATIO_TOLERANCE,
          zero_tolerance: dict | None = None) -> pd.DataFrame:
    """The scorecard with :data:`JUDGED_COLUMNS` added (row order kept)."""
    intervals = paper_intervals(frame)
    consumed = frame["consumed_by_fit"] if "consumed_by_fit" in frame else pd.Series("", index=frame.index)
    judged = []
    previous = None
    for i, r in frame.iterrows():
        if (previous is not None and _HALF_WIDTH_ROW.match(_text(r.quantity))
                and not math.isnan(intervals.loc[previous, "paper_low"]) and not math.isnan(_number(r.paper_value))):
            res = {k: "" for k in JUDGED_COLUMNS}
            res.update(status=NOT_JUDGED, note="the interval of the row above (used there)")
        else:
            res = judge_row(_text(r.quantity), r.paper_value, r.simulated_value, _text(r.unit), consumed.loc[i],
                            (intervals.loc[i, "paper_low"], intervals.loc[i, "paper_high"]),
                            intervals.loc[i, "simulated_half_width"], ratio_tolerance, zero_tolerance)
        pct = _number(r.get("sampling_percentile", math.nan))
        if not math.isnan(pct):  # the repeated protocol's verdict beside the ratio rule (issue 19)
            verdict = "consistent" if 2.5 <= pct <= 97.5 else "inconsistent"
            text = f"sampling: the paper's value at the {pct:.0f}th percentile of the repeated protocol ({verdict})"
            res["note"] = f"{res['note']}; {text}" if res["note"] else text
        judged.append(res)
        previous = i
    return pd.concat([frame.reset_index(drop=True), pd.DataFrame(judged, columns=JUDGED_COLUMNS)], axis=1)


def tolerance_rule_html(ratio_tolerance: float = RATIO_TOLERANCE, zero_tolerance: dict | None = None) -> str:
    """The rule as the page states it."""
    zero_tolerance = ZERO_TOLERANCE if zero_tolerance is None else zero_tolerance
    zero = " or ".join(f"{fmt(v)} for unit {html.escape(u)}" for u, v in zero_tolerance.items()) or "nothing"
    return (
        "<ul class='rule'>"
        "<li><b>Interval.</b> Where the paper quotes an interval (a ± half-width, a following "
        "“… its 95 % half-width” row, or a range such as “0.8-1.0 %”), a row agrees when the simulated "
        "value lies inside it, widened by the simulated value's own half-width where one is given. "
        "Shown: the difference Δ = simulated − paper.</li>"
        "<li><b>Difference.</b> Where the paper value is 0, the quantity is an intercept, or the signs "
        "differ, the comparison is Δ = simulated − paper. A paper 0 means “vanishes on the figure's "
        f"scale”: the row agrees when |simulated| ≤ {zero}; other units are not judged. Opposite "
        "signs disagree.</li>"
        f"<li><b>Ratio.</b> Otherwise the comparison is simulated / paper; a row agrees when the ratio "
        f"lies within a factor {ratio_tolerance:g} of 1 (between {1 / ratio_tolerance:.3g} and "
        f"{ratio_tolerance:g}).</li>"
        "<li>A “… its 95 % half-width” row that serves as the interval of the row above is not judged "
        "itself.</li>"
        "<li>Rows marked <span class='tag consumed'>consumed by fit</span> were used to fit a model "
        "parameter: they are no prediction and never count as agreement. Rows without a paper value "
        "are simulated only.</li></ul>")


_CSS = """
body { font-family: system-ui, -apple-system, 'Segoe UI', Roboto, sans-serif; margin: 1.2em; color: #1f2933;
       background: #fff; font-size: 13px; }
h1 { font-size: 1.35em; margin: 0 0 .3em 0; }
p, ul { max-width: 70em; line-height: 1.4; }
ul.rule { padding-left: 1.2em; }
table { border-collapse: collapse; width: 100%; }
th, td { border-bottom: 1px solid #d9dee3; padding: .28em .45em; vertical-align: top; text-align: left; }
th { position: sticky; top: 0; background: #334e68; color: #fff; font-weight: 600; z-index: 1; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
td.idx { color: #829ab1; text-align: right; }
td.quantity { min-width: 15em; }
#only-beyond:checked ~ table tbody tr:not(.disagrees):not(.no-simulated-value) { display: none; }
label.filter { display: inline-block; margin: .2em 0 .6em 0; cursor: pointer; }
tr.disagrees td { background: #fde8e8; }
tr.disagrees td.verdict { color: #9b1c1c; font-weight: 700; }
tr.no-simulated-value td { background: #fff3cd; }
tr.agrees td.verdict { color: #046c4e; }
tr.consumed-by-fit td { background: #eef0f3; font-style: italic; color: #52606d; }
tr.simulated-only td, tr.not-judged td { color: #52606d; }
.tag { padding: .05em .4em; border-radius: .5em; font-style: normal; }
.tag.disagrees { background: #fbd5d5; color: #9b1c1c; }
.tag.agrees { background: #def7ec; color: #046c4e; }
.tag.consumed { background: #e4e7eb; color: #3e4c59; }
"""


def _css_class(status: str) -> str:
    return status.replace(" ", "-")


_PILL = {AGREES: ("#def7ec", "#046c4e"), DISAGREES: ("#fbd5d5", "#9b1c1c"), CONSUMED: ("#e4e7eb", "#3e4c59"),
         SIMULATED_ONLY: ("#f0f4f8", "#52606d"), NOT_JUDGED: ("#f0f4f8", "#52606d"), MISSING: ("#fff3cd", "#8d6708")}


def calibrated_judgement(frame: pd.DataFrame, ratio_tolerance: float = RATIO_TOLERANCE,
                         zero_tolerance: dict | None = None) -> pd.DataFrame | None:
    """The rows with a ``calibrated_value``, judged with it (index kept); None when the column is absent or empty."""
    if "calibrated_value" not in frame or not frame.calibrated_value.notna().any():
        return None
    keep = frame.calibrated_value.notna()
    # an interval's "... its 95 % half-width" row under a calibrated row comes along, with the stage's half-width
    # (the calibrated model runs the same sequences at the same counts)
    half = frame.quantity.astype(str).map(lambda q: bool(_HALF_WIDTH_ROW.match(q))) & keep.shift(1, fill_value=False)
    sub = frame[keep | half].copy()
    sub["calibrated_value"] = sub["calibrated_value"].where(~half[keep | half], sub["simulated_value"])
    sub["simulated_value"] = sub["calibrated_value"]
    sub["consumed_by_fit"] = sub.get("calibrated_consumed_by_fit", "").fillna("")
    return judge(sub.reset_index(drop=True), ratio_tolerance, zero_tolerance).set_index(sub.index)


def summary_html(judged: pd.DataFrame) -> str:
    """One line of counts per status (inline styles, so it can be placed in another page too)."""
    counts = judged.status.value_counts()
    pills = "".join(
        f"<span class='{_css_class(s)}' style='display:inline-block;margin:0 .5em .3em 0;padding:.1em .5em;"
        f"border-radius:.8em;background:{_PILL[s][0]};color:{_PILL[s][1]}'>{counts[s]} {html.escape(STATUS_TEXT[s])}"
        "</span>" for s in STATUS_ORDER if counts.get(s, 0))
    return f"<p class='summary'>{len(judged)} rows: {pills}</p>"


def scorecard_html(frame: pd.DataFrame, title: str = "Reproduction scorecard",
                   ratio_tolerance: float = RATIO_TOLERANCE, zero_tolerance: dict | None = None,
                   intro: str = "") -> str:
    """One self-contained HTML page: summary counts, the tolerance rule and the judged table.

    ``intro`` is HTML placed under the title (the caller escapes it).
    """
    judged = judge(frame, ratio_tolerance, zero_tolerance)
    summary = summary_html(judged)
    calibrated = calibrated_judgement(frame, ratio_tolerance, zero_tolerance)
    if calibrated is not None:
        rows = calibrated.index
        summary = ("<p><b>Supplement model</b> (every row):</p>" + summary
                   + f"<p><b>Both models on the {len(rows)} rows the calibrated model was evaluated on</b> "
                   "(results/tables/predictions.csv; its train rows are consumed by the inference fit):</p>"
                   + "<p>supplement:</p>" + summary_html(judged.loc[rows]) + "<p>calibrated:</p>"
                   + summary_html(calibrated))
    head = ["#", "quantity", "paper", "simulated", "simulated vs paper", "tolerance", "unit", "source", "verdict"]
    if calibrated is not None:
        head.append("calibrated model")
    body = []
    for i, r in judged.iterrows():
        verdict = STATUS_TEXT[r.status] if r.status != CONSUMED else "consumed by fit (not a prediction)"
        if r.note and r.status != CONSUMED:
            verdict += f"; {r.note}"
        elif r.status == CONSUMED and ":" in r.note:
            verdict += " — " + r.note.split(":", 1)[1].strip()
        if _text(r.get("explanation", "")):
            verdict += f"; {_text(r.explanation)}"
        mark = {AGREES: "✓ ", DISAGREES: "✗ ", MISSING: "! "}.get(r.status, "")
        cells = [f"<td class='idx'>{i + 1}</td>", f"<td class='quantity'>{html.escape(_text(r.quantity))}</td>",
                 f"<td class='num'>{fmt(r.paper_value)}</td>", f"<td class='num'>{fmt(r.simulated_value)}</td>",
                 f"<td class='num'>{html.escape(r.comparison)}</td>", f"<td>{html.escape(r.tolerance)}</td>",
                 f"<td>{html.escape(_text(r.unit))}</td>", f"<td>{html.escape(_text(r.source))}</td>",
                 f"<td class='verdict'>{mark}{html.escape(verdict)}</td>"]
        if calibrated is not None:
            c = calibrated.loc[i] if i in calibrated.index else None
            cells.append("<td class='num'>–</td>" if c is None else
                         f"<td class='num'>{fmt(c.simulated_value)} ({html.escape(STATUS_TEXT[c.status])})</td>")
        body.append(f"<tr class='{_css_class(r.status)}' id='row-{i + 1}'>{''.join(cells)}</tr>")
    return (
        "<!doctype html>\n<html lang='en'><head><meta charset='utf-8'>"
        f"<title>{html.escape(title)}</title><style>{_CSS}</style></head><body>"
        f"<h1>{html.escape(title)}</h1>{intro}"
        f"<!--summary-->{summary}<!--/summary-->"
        f"<details open><summary><b>How rows are judged</b></summary>{tolerance_rule_html(ratio_tolerance, zero_tolerance)}</details>"
        "<input type='checkbox' id='only-beyond'> <label class='filter' for='only-beyond'>show only the rows beyond "
        "tolerance (and those without a simulated value)</label>"
        "<table><thead><tr>" + "".join(f"<th>{h}</th>" for h in head) + "</tr></thead><tbody>"
        + "\n".join(body) + "</tbody></table></body></html>\n")
