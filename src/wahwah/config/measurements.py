"""Measurement files: a chip's training data (and held-out numbers) as tidy CSV with a YAML sidecar.

One CSV per file, one measurement per row, ``#`` lines are comments; the sidecar ``<stem>.yaml``
beside it says what the file is (``description``), how its populations were read
(``populations``: ``measured`` through the readout chain, or ``corrected`` for SPAM) and,
optionally, for which ``device`` file. Columns (docs/modelling/measurements.md):

* required: ``kind``, ``target`` (driven transmon), ``transmon`` (the one read), ``envelope``,
  ``theta``, ``bias_point``, ``tg_ns``, ``value``, ``uncertainty`` (1 sd, > 0), ``source``;
* as played (blank where not applicable): ``Am``, ``fm_MHz``, ``beta_ns``, ``n_pulses``,
  ``phase_step_deg``; ``quantity`` (strobe rows: ``P2`` or ``leaked_fraction``); ``role``
  (``fit`` or ``held_out``; blank = the kind's default).

Each row maps onto one observable of the inference stage (:data:`KINDS`, :func:`observable_name`);
its pulse (bias point, t_g, target, envelope, theta) with the parameters as played becomes a
pulse-table row. Any error is one line naming the file, the row (CSV line number) and the column.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass, field
from pathlib import Path

from wahwah.config.configtools import ConfigError, load_yaml

# kind -> (unit of value, what it is, role by default)
KINDS = {
    "strobe": ("1", "final population after n_pulses pulses on target with phase step phase_step_deg (Figs. 2, S2)",
               "fit"),
    "phase": ("deg", "|induced virtual-Z phase| of the spectator `transmon` per pulse on `target` (echo)", "fit"),
    "beta": ("ns", "DRAG beta of target's tuned-up pi pulse (A and beta free)", "fit"),
    "leakage": ("1", "max over the phase of P2 of the spectator after the train of Wah-Wah pulses at (Am, fm_MHz): "
                "beta_ns as played, or blank at the strobe bias point for the measured procedure (Fig. S3)", "fit"),
    "rb": ("1", "randomized-benchmarking error per step: held out, never fitted (predicted by the workflow)",
           "held_out"),
}
HELD_OUT_KINDS = ("rb",)  # never fitted, whatever the row or the command line says
REQUIRED = ("kind", "target", "transmon", "envelope", "theta", "bias_point", "tg_ns", "value", "uncertainty", "source")
OPTIONAL = ("quantity", "Am", "fm_MHz", "beta_ns", "n_pulses", "phase_step_deg", "role")
THETA_TAG = {"pi": "pi", "pi/2": "pi2"}
SIDECAR_KEYS = {"description": str, "populations": str, "device": str}
POPULATIONS = ("measured", "corrected")


@dataclass
class Measurements:
    """The rows of measurement files, mapped onto observables; the pulses as played; the strobe settings."""

    rows: list = field(default_factory=list)  # dicts: file, line, kind, name, value, sigma, source, role
    pulses: dict = field(default_factory=dict)  # table key -> (pulse-table row, "file:line")
    strobe: dict = field(default_factory=dict)  # bias_point, tg_ns, n_pulses, phase_step_deg {theta: deg}, where
    sidecars: dict = field(default_factory=dict)  # file -> sidecar mapping

    def observations(self) -> list[dict]:
        """The fit rows as ``inference.observations`` entries {name, value, sigma, source}, in file order."""
        return [{"name": r["name"], "value": r["value"], "sigma": r["sigma"], "source": r["source"]}
                for r in self.rows if r["role"] == "fit"]

    def held_out(self) -> list[dict]:
        return [r for r in self.rows if r["role"] == "held_out"]

    def pulse_table(self) -> list[dict]:
        return [row for row, _ in self.pulses.values()]


def _fail(path, line, column, message):
    where = f"{path}: row {line}" if line else str(path)
    raise ConfigError(f"{where}, column '{column}': {message}" if column else f"{where}: {message}")


def _number(path, line, column, text, integer=False):
    try:
        value = float(text)
    except ValueError:
        _fail(path, line, column, f"'{text}' is not a number")
    if integer and value != int(value):
        _fail(path, line, column, f"'{text}' is not a whole number")
    return int(value) if integer else value


def read_sidecar(path: Path) -> dict:
    """The sidecar ``<stem>.yaml`` of measurement file ``path`` (validated)."""
    side = path.with_suffix(".yaml")
    if not side.exists():
        _fail(path, None, None, f"no sidecar {side} (description, populations: measured|corrected)")
    meta = load_yaml(side, "measurement sidecar") or {}
    for key, value in meta.items():
        if key not in SIDECAR_KEYS:
            _fail(side, None, None, f"key '{key}': unknown; allowed: {sorted(SIDECAR_KEYS)}")
        if not isinstance(value, SIDECAR_KEYS[key]):
            _fail(side, None, None, f"key '{key}': must be a string")
    for key in ("description", "populations"):
        if key not in meta:
            _fail(side, None, None, f"key '{key}': missing")
    if meta["populations"] not in POPULATIONS:
        _fail(side, None, None, f"key 'populations': '{meta['populations']}'; allowed: {list(POPULATIONS)}")
    return meta


def _csv_rows(path: Path):
    """(line number, {column: text}) of the data rows; the header is the first non-comment line."""
    with open(path, newline="") as fh:
        lines = [(i, text) for i, text in enumerate(fh, 1) if text.strip() and not text.lstrip().startswith("#")]
    if not lines:
        _fail(path, None, None, "no header row")
    parsed = list(csv.reader([t for _, t in lines]))
    header = [h.strip() for h in parsed[0]]
    for col in REQUIRED:
        if col not in header:
            _fail(path, lines[0][0], col, f"missing column; required: {list(REQUIRED)}")
    for col in header:
        if col not in REQUIRED + OPTIONAL:
            _fail(path, lines[0][0], col, f"unknown column; allowed: {list(REQUIRED + OPTIONAL)}")
    for (line, _), cells in zip(lines[1:], parsed[1:]):
        if len(cells) != len(header):
            _fail(path, line, header[min(len(cells), len(header) - 1)], f"{len(cells)} cells, header has {len(header)}")
        yield line, {h: c.strip() for h, c in zip(header, cells)}


def observable_name(kind: str, r: dict, strobe_bias: int, strobe_tg: float) -> tuple[str | None, str, str]:
    """(observable name, or None with the offending column and what is allowed) of one parsed row."""
    target, transmon, env, theta, tag = r["target"], r["transmon"], r["envelope"], r["theta"], THETA_TAG[r["theta"]]
    at = f"the strobe experiments' bias point {strobe_bias} and t_g = {strobe_tg:g} ns (their first row)"
    if kind in ("strobe", "phase") and r["bias_point"] != strobe_bias:
        return None, "bias_point", at
    if kind in ("strobe", "phase", "leakage") and r["tg_ns"] != strobe_tg:
        return None, "tg_ns", at
    if kind == "strobe":
        if target != "qa":
            return None, "target", "qa (the pulse train drives Q_a)"
        if env not in ("drag", "wahwah"):
            return None, "envelope", "drag or wahwah"
        q = r["quantity"] or "P2"
        if q == "leaked_fraction" and transmon != "qb":
            return None, "transmon", "qb (the leaked fraction is P2b / initial P1b)"
        if q not in ("P2", "leaked_fraction"):
            return None, "quantity", "P2 or leaked_fraction"
        name = "fig2" if theta == "pi" else "figS2"
        return f"{name}_{env}_{tag}_{'P2' + transmon[1] if q == 'P2' else q}", "", ""
    if kind == "phase":
        if (transmon, target, env) == ("qb", "qa", "wahwah"):
            return f"phase_qb_wahwah_{tag}_deg", "", ""
        if (transmon, target, env) == ("qa", "qb", "drag"):
            return f"phase_qa_drag_{tag}_deg", "", ""
        return None, "envelope", "transmon qb under target qa's wahwah pulses, or transmon qa under target qb's drag"
    if kind == "beta":
        if env != "drag" or theta != "pi" or transmon != target:
            return None, "envelope", "envelope drag, theta pi, transmon = target (the tuned-up pi pulse)"
        if target == "qb" and (r["tg_ns"] != strobe_tg or r["bias_point"] != strobe_bias):
            return None, "tg_ns", f"Q_b's beta at the strobe bias point {strobe_bias} and t_g = {strobe_tg:g} ns"
        if target == "qa" and r["bias_point"] != strobe_bias:
            return None, "bias_point", f"the strobe bias point {strobe_bias}"
        return f"beta_{target}_drag_tg{r['tg_ns']:g}_ns", "", ""
    if kind == "leakage":
        if (target, transmon, env) != ("qa", "qb", "wahwah"):
            return None, "envelope", "target qa, envelope wahwah, transmon qb (leakage of the spectator)"
        if r["bias_point"] == strobe_bias:
            if r["beta_ns"] is not None:
                return None, "beta_ns", "blank at the strobe bias point (the measured procedure interpolates beta)"
            return f"figS3_{tag}_max_P2b", "", ""
        if r["beta_ns"] is None:
            return None, "beta_ns", "the played beta away from the strobe bias point"
        return f"bias{r['bias_point']}_wahwah_{tag}_max_P2b", "", ""
    return f"rb_{transmon}_{r['quantity'] or 'eps'}", "", ""  # held out: a name to report it by, never fitted


def read_measurements(paths, device: dict, hold_out=(), strobe: dict | None = None) -> Measurements:
    """Parse and check measurement files against the device mapping ``device`` (validated).

    ``hold_out``: kinds kept out of the fit (predicted instead). ``strobe``: the strobe bias point and
    t_g to require (the run config's ``stroboscopic``); default: those of the first strobe or phase row.
    Raises ConfigError (file, row, column) on an unknown kind, a missing column, an uncertainty <= 0,
    a pulse the device cannot play, a held-out kind given role fit, a transmon the device lacks.
    """
    for k in hold_out:
        if k not in KINDS:
            raise ConfigError(f"command line (--hold-out): '{k}' is not a kind; allowed: {sorted(KINDS)}")
    out = Measurements()
    transmons, drives = sorted(device["transmons"]), sorted(device.get("drives", {}))
    bias_points = sorted(int(b) for b in device["bias_points"])
    parsed = []
    for path in map(Path, paths):
        if not path.exists():
            _fail(path, None, None, "no such measurement file")
        out.sidecars[str(path)] = read_sidecar(path)
        for line, cells in _csv_rows(path):
            parsed.append((path, line, _parse_row(path, line, cells, hold_out, bias_points, drives, transmons)))
    first = next(((p, n, r) for p, n, r in parsed if r["kind"] in ("strobe", "phase")), None)
    if strobe:
        out.strobe = {"bias_point": strobe["bias_point"], "tg_ns": float(strobe["tg_ns"])}
    elif first:
        out.strobe = {"bias_point": first[2]["bias_point"], "tg_ns": first[2]["tg_ns"]}
    if first:
        out.strobe["where"] = f"{first[0]}: row {first[1]}"
    seen = {}
    for path, line, r in parsed:
        kind = r["kind"]
        sb, st = out.strobe.get("bias_point", r["bias_point"]), out.strobe.get("tg_ns", r["tg_ns"])
        name, col, allowed = observable_name(kind, r, sb, float(st))
        if name is None:
            _fail(path, line, col, f"no {kind} observable is simulated for this row; allowed: {allowed}")
        if name in seen:
            _fail(path, line, "kind", f"the same measurement ({name}) as {seen[name]}; allowed: once")
        seen[name] = f"{path}: row {line}"
        if kind == "strobe":
            _strobe_settings(out, path, line, r)
        if kind in ("strobe", "phase", "leakage"):
            _played(out, path, line, r)
        out.rows.append({"file": str(path), "line": line, "kind": kind, "name": name, "value": r["value"],
                         "sigma": r["uncertainty"], "source": r["source"], "role": r["role"]})
    return out


def _parse_row(path, line, cells, hold_out, bias_points, drives, transmons) -> dict:
    """One CSV row's cells, typed and checked (kind, transmons, numbers, uncertainty, role, playable pulse)."""
    for col in REQUIRED:
        if not cells[col]:
            _fail(path, line, col, "empty; required")
    kind = cells["kind"]
    if kind not in KINDS:
        _fail(path, line, "kind", f"unknown kind '{kind}'; allowed: {sorted(KINDS)}")
    for col in ("target", "transmon"):
        if cells[col] not in transmons:
            _fail(path, line, col, f"no transmon '{cells[col]}' in the device; allowed: {transmons}")
    if cells["theta"] not in THETA_TAG:
        _fail(path, line, "theta", f"'{cells['theta']}'; allowed: {list(THETA_TAG)}")
    r = {c: cells.get(c, "") for c in REQUIRED + OPTIONAL}
    r["bias_point"] = _number(path, line, "bias_point", r["bias_point"], integer=True)
    for col in ("tg_ns", "value", "uncertainty"):
        r[col] = _number(path, line, col, r[col])
    for col in ("Am", "fm_MHz", "beta_ns", "phase_step_deg"):
        r[col] = _number(path, line, col, r[col]) if r[col] else None
    r["n_pulses"] = _number(path, line, "n_pulses", r["n_pulses"], integer=True) if r["n_pulses"] else None
    if r["uncertainty"] <= 0:
        _fail(path, line, "uncertainty", f"{r['uncertainty']:g}; allowed: > 0 (1 sd)")
    role = r["role"] or KINDS[kind][2]
    if role not in ("fit", "held_out"):
        _fail(path, line, "role", f"'{role}'; allowed: fit, held_out, or blank")
    if kind in HELD_OUT_KINDS and role == "fit":
        _fail(path, line, "role", f"kind '{kind}' is held out: predicted, never fitted; allowed: held_out")
    r["role"] = "held_out" if kind in hold_out else role
    _check_playable(path, line, r, kind, bias_points, drives)
    return r


def _check_playable(path, line, r, kind, bias_points, drives):
    """A pulse the device can play: a bias point it has, a drive at the target's carrier, the envelope's shape."""
    if r["bias_point"] not in bias_points:
        _fail(path, line, "bias_point", f"the device has no bias point {r['bias_point']}; allowed: {bias_points}")
    if r["target"] not in drives:
        _fail(path, line, "target", f"the device has no drive at {r['target']}'s carrier; allowed: {drives}")
    if r["tg_ns"] <= 0:
        _fail(path, line, "tg_ns", f"{r['tg_ns']:g}; allowed: > 0")
    if r["envelope"] not in ("drag", "wahwah"):
        _fail(path, line, "envelope", f"'{r['envelope']}'; allowed: drag, wahwah")
    if r["envelope"] == "wahwah" and r["target"] != "qa":
        _fail(path, line, "target", "Wah-Wah pulses are defined for the Q_a drive; allowed: qa")
    if r["envelope"] == "drag" and any(r[c] not in (None, 0.0) for c in ("Am", "fm_MHz")):
        _fail(path, line, "Am", "a drag pulse has no sideband modulation; allowed: blank or 0")
    if r["envelope"] == "wahwah" and kind != "beta":
        for col in ("Am", "fm_MHz"):
            if r[col] is None:
                _fail(path, line, col, "empty; required for a Wah-Wah pulse as played")
        if abs(r["Am"]) > 1:
            _fail(path, line, "Am", f"{r['Am']:g}: the modulation would invert the envelope; allowed: -1 <= Am <= 1")
        if r["fm_MHz"] < 0:
            _fail(path, line, "fm_MHz", f"{r['fm_MHz']:g}; allowed: >= 0")
    if kind in ("strobe", "phase") and r["beta_ns"] is None:
        _fail(path, line, "beta_ns", "empty; required: the beta of the pulse as played")


def _strobe_settings(out, path, line, r):
    """Strobe rows share n_pulses; phase_step_deg is one per theta."""
    for col in ("n_pulses", "phase_step_deg"):
        if r[col] is None:
            _fail(path, line, col, "empty; required for a strobe row")
    prev = out.strobe.get("n_pulses")
    if prev is not None and prev != r["n_pulses"]:
        _fail(path, line, "n_pulses", f"{r['n_pulses']}: the strobe rows differ ({prev} before); allowed: {prev}")
    steps = out.strobe.setdefault("phase_step_deg", {})
    if steps.get(r["theta"], r["phase_step_deg"]) != r["phase_step_deg"]:
        _fail(path, line, "phase_step_deg", f"{r['phase_step_deg']:g}: the {r['theta']} strobe rows differ; "
              f"allowed: {steps[r['theta']]:g}")
    out.strobe["n_pulses"], steps[r["theta"]] = r["n_pulses"], r["phase_step_deg"]


def _played(out, path, line, r):
    """Record the row's pulse as played; rows playing the same pulse must agree on its parameters."""
    key = (r["bias_point"], r["tg_ns"], r["target"], r["envelope"], r["theta"])
    row = {"bias_point": r["bias_point"], "tg_ns": r["tg_ns"], "target": r["target"], "envelope": r["envelope"],
           "theta": r["theta"]}
    for col in ("Am", "fm_MHz", "beta_ns") if r["envelope"] == "wahwah" else ("beta_ns",):
        if r[col] is not None:
            row[col] = r[col]
    if key in out.pulses:
        before, where = out.pulses[key]
        for col, value in row.items():
            if col in before and before[col] != value:
                _fail(path, line, col, f"{value:g}, but {where} plays the same pulse with {before[col]:g}; "
                      "allowed: one set of parameters per pulse")
        row = {**before, **row}
        out.pulses[key] = (row, where)
    else:
        out.pulses[key] = (row, f"{path}: row {line}")


def check_against_run(m: Measurements, cfg: dict) -> None:
    """The workflow plays ``pulses.table`` and ``stroboscopic``'s bias point, t_g and train length: the files'
    pulses and trains as played must be those (their phase steps may differ: the inference stage plays the
    measured ones, ``inference_stroboscopic`` of the run config)."""
    s = cfg["stroboscopic"]
    if m.strobe:
        where = m.strobe["where"]
        for col in ("bias_point", "tg_ns", "n_pulses"):
            if col in m.strobe and float(m.strobe[col]) != float(s[col]):
                raise ConfigError(f"{where}, column '{col}': {m.strobe[col]:g}, but the run's stroboscopic.{col} is "
                                  f"{s[col]:g}; allowed: {s[col]:g}")
    table = {(r["bias_point"], float(r["tg_ns"]), r["target"], r["envelope"], r["theta"]): r
             for r in cfg["pulses"]["table"]}
    for key, (row, where) in m.pulses.items():
        if key not in table:
            raise ConfigError(f"{where}: the pulse {key} is not in the run's pulses.table; allowed: a pulse it lists")
        for col in ("Am", "fm_MHz", "beta_ns"):
            if col in row and float(table[key].get(col, 0.0)) != row[col]:
                raise ConfigError(f"{where}, column '{col}': {row[col]:g}, but the run's pulses.table plays "
                                  f"{table[key].get(col, 0.0):g}; allowed: the value the workflow plays")
