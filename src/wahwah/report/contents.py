"""What the HTML report (``snakemake --report``) holds: its figures in paper order, their captions with the
run's numbers, and the tables the run builds.

Pure functions of the workflow's declared targets, its rules and the run config, so that
``workflow/rules/report.smk`` only declares the copy rules: :func:`report_contents` gathers it all.
Figures are the ``results/figures/<name>.png`` among the targets; tables the
``results/tables/<name>.csv`` and ``results/chip/<name>.csv`` among the targets or read (as static
inputs, transitively) by the rules that make them. Captions come from
``workflow/report/captions.yaml``, their ``{name}`` fields filled by :func:`caption_values`.
Imports nothing heavy: the workflow calls this at parse time.
"""

from __future__ import annotations

import os
import re
from dataclasses import dataclass
from pathlib import Path

CATEGORIES = {"scorecard": "1. Scorecard", "main": "2. Main-text figures",
              "supplement": "3. Supplementary figures", "beyond": "4. Beyond the paper", "tables": "5. Tables"}
# Figures beyond the paper, in the order of the stages that make them; others follow by name.
BEYOND_ORDER = ["coherence", "virtual_z", "idle_model", "speed_limit", "speed_limit_map", "quantum_speed_limit",
                "robustness", "rb_decays", "rb_budget", "rb_noise", "tuneup", "qpt_ptm", "qpt_budget", "inference",
                "predictions", "sensitivity", "chip_map", "simultaneous_rb"]
TABLE_FOLDERS = {"tables": "", "chip": "chip_"}  # results/<folder>/<name>.csv is report table <prefix><name>

# Each figure and table links to its page of the docs (docs/, built by `sphinx-build -W -b html docs docs/_build/html`).
# The link is DOCS_URL + page + ".html": by default the docs built in the same clone, relative to
# results/report.html; the environment variable WAHWAH_DOCS_URL (a base URL ending in "/") points at another copy.
DOCS_URL = "../docs/_build/html/"
DOCS_URL_VARIABLE = "WAHWAH_DOCS_URL"
DOCS_PAGES = {  # figure or table name (exact, else its longest listed prefix) -> docs page; tests/test_docs.py
    "scorecard": "results", "fig1": "modelling/device", "fig2": "modelling/device", "figS2": "modelling/device",
    "gates": "modelling/device", "figS3": "modelling/landscape", "wahwah_optima": "modelling/landscape",
    "speed_limit": "modelling/landscape", "coherence": "modelling/decoherence", "virtual_z": "modelling/decoherence",
    "idle_model": "modelling/decoherence", "t2": "modelling/decoherence", "fig3": "modelling/rb", "figS4": "modelling/rb",
    "rb_": "modelling/rb", "estimator_": "modelling/rb", "fig4": "modelling/qpt", "figS5": "modelling/qpt",
    "qpt": "modelling/qpt", "tuneup": "modelling/readout", "readout": "modelling/readout",
    "inference": "modelling/inference", "predictions": "modelling/inference", "sensitivity": "modelling/inference",
    "speed_limit_map": "modelling/speed_limit_map", "quantum_speed_limit": "modelling/speed_limit_map",
    "speed_limits": "modelling/speed_limit_map", "robustness": "modelling/robustness",
    "optimal_pulses": "modelling/optimal", "chip": "modelling/chip", "simultaneous_rb": "modelling/chip",
    "alt_drag_anatomy": "modelling/alt_drag_anatomy", "qpt_distribution": "modelling/qpt_distribution",
    "inference_loo": "modelling/inference_loo", "model_comparison": "modelling/model_comparison",
    "beyond_rwa": "modelling/model_comparison",
}
DOCS_FALLBACK = "modelling/index"  # a figure or table without an entry


def docs_page(name: str) -> str:
    """The docs page (path under docs/, no suffix) of report figure or table ``name``."""
    if name in DOCS_PAGES:
        return DOCS_PAGES[name]
    prefixes = [p for p in DOCS_PAGES if name.startswith(p)]
    return DOCS_PAGES[max(prefixes, key=len)] if prefixes else DOCS_FALLBACK


def docs_link(name: str, base: str | None = None) -> str:
    """The URL of ``name``'s docs page: ``base`` (default: $WAHWAH_DOCS_URL, else :data:`DOCS_URL`) + page + .html."""
    if base is None:
        base = os.environ.get(DOCS_URL_VARIABLE) or DOCS_URL
    return f"{base}{docs_page(name)}.html"


def declared(pattern: str, paths) -> list[str]:
    """Names captured by ``pattern`` (group 1, full match) in ``paths``, first occurrence first."""
    names = []
    for p in map(str, paths):
        m = re.fullmatch(pattern, p)
        if m and m.group(1) not in names:
            names.append(m.group(1))
    return names


def _natural(text: str) -> list:
    return [int(t) if t.isdigit() else t for t in re.split(r"(\d+)", text)]


def figure_section(name: str) -> str:
    """main (fig<n>), supplement (figS<n>, figS<n>_...) or beyond (every other figure)."""
    if re.fullmatch(r"fig\d+", name):
        return "main"
    if re.fullmatch(r"figS\d+(_.+)?", name):
        return "supplement"
    return "beyond"


def figure_order(name: str) -> tuple:
    """Sort key: the paper's order, then the stage order of :data:`BEYOND_ORDER`, then by name (numbers as numbers)."""
    section = ["main", "supplement", "beyond"].index(figure_section(name))
    if section < 2:
        return (section, _natural(name))
    rank = BEYOND_ORDER.index(name) if name in BEYOND_ORDER else len(BEYOND_ORDER)
    return (section, [rank, *_natural(name)])


# Caption fields.

def setting(run: dict, *path, default="?"):
    """``run[path[0]][path[1]]...``, or ``default`` where a key is missing."""
    node = run
    for key in path:
        if not isinstance(node, dict) or key not in node:
            return default
        node = node[key]
    return node


def _num(x) -> str:
    return f"{x:g}" if isinstance(x, (int, float)) and not isinstance(x, bool) else str(x)


def _nums(xs) -> str:
    return ", ".join(_num(x) for x in xs) if isinstance(xs, (list, tuple)) else _num(xs)


def _span(xs) -> str:
    return f"{_num(min(xs))} to {_num(max(xs))}" if isinstance(xs, (list, tuple)) and xs else _num(xs)


def _noise(tau) -> str:
    if tau is None:
        return "quasi-static"
    if tau == "fitted":
        return "correlated, τ_c fitted to RB"
    return f"correlated, τ_c = {_num(tau)} µs"


def _percent(x) -> str:
    return _num(100 * x) if isinstance(x, (int, float)) else "?"


def caption_values(run: dict, rb_main_tg="?", rb_s4_tg="?") -> dict[str, str]:
    """The ``{name}`` fields of the captions, as text, from the validated run config (``?`` where a key is missing);
    ``rb_main_tg`` (ns) and ``rb_s4_tg`` (ns, a list) are the RB stage's gate times (rb.smk)."""
    def cfg(*path, default="?"):
        return setting(run, *path, default=default)

    def times(*path):
        value = cfg(*path, default=1)
        return value if isinstance(value, (int, float)) else 1

    target_eps = cfg("rb", "noise_fit", "target_eps")
    return {
        "bias_points": _nums(cfg("bias_points")), "gate_times": _nums(cfg("gate_times_ns")),
        "levels": _num(cfg("numerics", "levels")), "dt": _num(cfg("numerics", "dt_ns")),
        "strobe_bias": _num(cfg("stroboscopic", "bias_point")), "strobe_tg": _num(cfg("stroboscopic", "tg_ns")),
        "strobe_tb": _num(cfg("stroboscopic", "buffer_ns")), "strobe_pulses": _num(cfg("stroboscopic", "n_pulses")),
        "strobe_parameters": _num(cfg("stroboscopic", "pulse_parameters")),
        "phase_pi": _num(cfg("stroboscopic", "phase_step_deg", "pi")),
        "phase_pi2": _num(cfg("stroboscopic", "phase_step_deg", "pi/2")),
        "ls_pulses": _num(cfg("landscape", "n_pulses")), "ls_phases": _num(cfg("landscape", "n_phases")),
        "ls_nAm": _num(cfg("landscape", "n_Am")), "ls_nfm": _num(cfg("landscape", "n_fm")),
        "ls_Am_min": _num(cfg("landscape", "Am_min")), "ls_Am_max": _num(cfg("landscape", "Am_max")),
        "ls_fm_min": _num(cfg("landscape", "fm_min_MHz")), "ls_fm_max": _num(cfg("landscape", "fm_max_MHz")),
        "proc_phases": _num(cfg("landscape", "measured_procedure", "n_phases")),
        "coh_points": _num(cfg("decoherence", "coherence", "points")),
        "tau_qa": _noise(cfg("decoherence", "correlation_time_us", "qa", default=None)),
        "tau_qb": _noise(cfg("decoherence", "correlation_time_us", "qb", default=None)),
        "vz_nmax": _num(cfg("decoherence", "virtual_z", "n_max")),
        "vz_scan_points": _num(cfg("decoherence", "virtual_z", "coupling_scan", "points")),
        "idle_transmon": {"qa": "Q_a", "qb": "Q_b"}.get(cfg("decoherence", "idling", "transmon"), "?"),
        "idle_points": _num(cfg("decoherence", "idling", "points")),
        "idle_tmax": _num(cfg("decoherence", "idling", "t_max_us")),
        "rb_main_tg": _num(rb_main_tg), "rb_s4_tg": _nums(rb_s4_tg),
        "rb_trains": _num(cfg("rb", "trains")), "rb_randomisations": _num(cfg("rb", "randomisations")),
        "rb_sequences": _num(times("rb", "trains") * times("rb", "randomisations")),
        "rb_span": _num(cfg("rb", "span_us")), "rb_bootstrap": _num(cfg("rb", "bootstrap_resamples")),
        "protocol_repeats": _num(cfg("protocol", "repeats")), "protocol_shots": _nums(cfg("protocol", "shots")),
        "rb_target_eps": f"{100 * target_eps:g} %" if isinstance(target_eps, (int, float)) else "?",
        "rb_noise_taus": _nums(cfg("rb", "noise_fit", "correlation_times_us")),
        "qpt_tidle": _span(cfg("qpt", "t_idle_us")), "qpt_tg": _nums(cfg("qpt", "gate_times_ns")),
        "qpt_shots": _num(cfg("qpt", "shots_per_sequence")),
        "qpt_sequences": _num(times("qpt", "trains") * times("qpt", "randomisations")),
        "qpt_heatmap": _num(cfg("qpt", "heatmap_t_idle_us")),
        "qpt_budget_tg": _nums(cfg("qpt", "budget", "gate_times_ns")),
        "inf_profile": str(cfg("inference", "profile", "parameter")),
        "inf_observations": _num(len(cfg("inference", "observations", default=[]))),
        "inf_draws": _num(cfg("inference", "predictive", "draws")),
        "inf_tg": _num(cfg("inference", "predictive", "tg_ns")),
        "inf_rb_sequences": _num(cfg("inference", "predictive", "rb_sequences")),
        "sm_max_p2b": _num(cfg("speed_map", "max_P2b")), "sm_max_err": _num(cfg("speed_map", "max_gate_error")),
        "sm_delta_min": _num(cfg("speed_map", "delta_MHz", "min")),
        "sm_delta_max": _num(cfg("speed_map", "delta_MHz", "max")),
        "sm_tg_min": _num(cfg("speed_map", "tg_ns", "min")), "sm_tg_max": _num(cfg("speed_map", "tg_ns", "max")),
        "sm_bias": _num(cfg("speed_map", "bias_point")), "sm_operating": _num(cfg("speed_map", "operating_tg_ns")),
        "rob_bias": _num(cfg("beyond", "bias_point")), "rob_delta": _num(cfg("beyond", "delta_error_MHz")),
        "rob_amp_pct": _percent(cfg("beyond", "amplitude_error")),
        "rob_max_p2b": _num(cfg("beyond", "max_P2b")),
        "rob_rate": _num(cfg("beyond", "awg", "sample_rate_GSps", default=None) or cfg("pulses", "sample_rate_GSps")),
        "rob_bw": _num(cfg("beyond", "awg", "bandwidth_MHz")),
        "rob_filter": str(cfg("beyond", "awg", "filter")).replace("_", "-"),
        "rob_bits": "/".join(_num(b) for b in cfg("beyond", "awg", "bits", default=["?"])),
        "qsl_tg_min": _num(cfg("beyond", "bound", "tg_ns", "min")),
        "qsl_tg_max": _num(cfg("beyond", "bound", "tg_ns", "max")),
        "qsl_tg_step": _num(cfg("beyond", "bound", "tg_ns", "step")),
        "qsl_thresholds": _nums(cfg("beyond", "bound", "thresholds")),
        "qsl_delta_min": _num(cfg("beyond", "bound", "delta_MHz", "min")),
        "qsl_delta_max": _num(cfg("beyond", "bound", "delta_MHz", "max")),
        "qsl_bound": _num(cfg("optimal", "max_amplitude_MHz")),
        "ro_shots": _num(cfg("readout", "shots")), "ro_tg": _num(cfg("readout", "tg_ns")),
        "ro_bias": _num(cfg("rb", "bias_point")),
        "ro_fraction_pct": _percent(cfg("readout", "tuneup_fraction")),
    }


class _KeepMissing(dict):
    def __missing__(self, key):
        return "{" + key + "}"


def fill(text, values: dict, **extra) -> str:
    """``text`` with its {name} fields from ``values`` (and ``extra``); unknown fields stay as they are."""
    return str(text).format_map(_KeepMissing({**values, **extra}))


# Tables.

def table_name(path) -> str:
    """Report name of a table file: results/tables/<name>.csv -> <name>, results/chip/<name>.csv -> chip_<name>."""
    folder, stem = Path(path).parent.name, Path(path).stem
    return TABLE_FOLDERS[folder] + stem


def tables_the_run_builds(targets, rules) -> dict[str, str]:
    """{report name: path} of the tables (results/tables/*.csv, results/chip/*.csv) in ``targets`` and those the
    rules making them read (their static inputs, transitively): every table `rule all` writes, and no optional
    stage's table. ``rules``: Snakemake's rules (``workflow.rules``; ``all`` is skipped); input functions are
    not followed. A rule produces a path where one of its products (outputs, logs, benchmark) matches it, as
    ``Rule.is_producer`` decides, with each rule's patterns taken once (the walk asks every rule about every path).
    """
    from snakemake.io import apply_wildcards  # loaded already where the workflow calls this

    producers = [(r, [o.regex() for o in r.products()]) for r in rules if r.name != "all"]
    todo, seen, tables = [str(t) for t in targets], set(), []
    pattern = rf"results/({'|'.join(TABLE_FOLDERS)})/[^/]+\.csv"
    while todo:
        path = todo.pop(0)
        if path in seen or not path.startswith("results/"):
            continue
        seen.add(path)
        if re.fullmatch(pattern, path) and path not in tables:
            tables.append(path)
        for r, patterns in producers:
            if not any(p.match(path) for p in patterns):
                continue
            wildcards = r.get_wildcards(path)
            for item in r.input:
                if isinstance(item, str):  # input functions are skipped
                    try:
                        todo.append(apply_wildcards(str(item), wildcards))
                    except Exception:  # a wildcard the output does not define
                        pass
    return {table_name(p): p for p in tables}


# Entries of the report.

def figure_entry(name: str, captions: dict) -> tuple[dict | None, dict]:
    """(the caption entry of a figure: its own, the Fig. S3 panel one, or None; its extra fields)."""
    entries = captions.get("figures", {})
    if name in entries:
        return entries[name], {}
    m = re.fullmatch(r"figS3_bias(\d+)_tg([\d.]+)", name)
    if m and "figS3_panel" in entries:
        return entries["figS3_panel"], {"bias": m.group(1), "tg": m.group(2)}
    return None, {}


def figure_info(figures: list[str], targets, captions: dict, values: dict) -> dict[str, dict]:
    """Per figure: its report category, caption, plotted-data CSV (a target, or "") and labels (#, figure, shows);
    # counts within each section in the order of ``figures``."""
    info, count = {}, {}
    targets = set(map(str, targets))
    for name in figures:
        section = figure_section(name)
        count[section] = count.get(section, 0) + 1
        entry, extra = figure_entry(name, captions)
        csv = next((c for c in (name, name.split("_")[0]) if f"results/figures/{c}.csv" in targets), None)
        if entry is None:
            caption = f"Figure {name} of the workflow (no caption written yet in workflow/report/captions.yaml)."
            label, shows = name, name.replace("_", " ")
        else:
            caption = fill(entry["caption"], values, **extra)
            label = fill(entry.get("label", name), values, **extra) if section != "beyond" else name
            shows = fill(entry.get("shows", ""), values, **extra)
        info[name] = {"category": CATEGORIES[section], "caption": caption,
                      "data": f"results/figures/{csv}.csv" if csv else "", "docs": docs_link(name),
                      "labels": {"#": f"{count[section]:02d}", "figure": label, "shows": shows}}
    return info


def table_info(tables: list[str], captions: dict, values: dict) -> dict[str, dict]:
    """Per table: its labels (#, file, holds) and what it holds."""
    # Label names sort as they should be shown (the report lists labels in alphabetical order).
    info = {}
    entries = captions.get("tables", {})
    for i, name in enumerate(tables, start=1):
        holds = fill(entries.get(name, f"table {name}"), values)
        info[name] = {"labels": {"#": f"{i:02d}", "file": f"{name}.csv", "holds": holds}, "holds": holds,
                      "docs": docs_link(name)}
    return info


def one_of(names) -> str:
    """A regex matching exactly one of ``names`` (none: a regex that matches nothing)."""
    return "|".join(re.escape(n) for n in names) or "(?!)"


@dataclass(frozen=True)
class ReportContents:
    """The report's figures (paper order) and tables (scorecard first), with their entries."""

    figures: list[str]
    figure_info: dict[str, dict]
    table_paths: dict[str, str]  # report name -> results/ path
    tables: list[str]
    table_info: dict[str, dict]
    caption_values: dict[str, str]


def report_contents(targets, rules, run: dict, captions: dict, rb_main_tg="?", rb_s4_tg="?") -> ReportContents:
    """Everything the report rules need, from the workflow's targets and rules, the run config and the captions."""
    values = caption_values(run, rb_main_tg, rb_s4_tg)
    figures = sorted(declared(r"results/figures/([^/]+)\.png", targets), key=figure_order)
    paths = tables_the_run_builds(targets, rules)
    tables = sorted(paths, key=lambda t: t != "scorecard")  # the scorecard first
    return ReportContents(figures, figure_info(figures, targets, captions, values), paths, tables,
                          table_info(tables, captions, values), values)
