# HTML report (`snakemake --report results/report.html`): the judged scorecard first, then every
# figure in paper order (main text, supplement, beyond the paper), then every table to download.
# Generic over what the stages declare, so new figures and tables join by themselves: figures
# are the results/figures/<name>.png in ALL_TARGETS, tables the results/tables/<name>.csv in
# ALL_TARGETS or read by the rules that make ALL_TARGETS (tables_the_run_builds). The stage
# rules stay untouched: small local copy rules flag the copies under results/report/ for the
# report. Captions: workflow/report/ (captions.yaml; *.rst templates; style.css).
# Include this file after every stage (it reads ALL_TARGETS at parse time).
import re

import yaml
from snakemake.io import apply_wildcards
from wahwah.report.html import RATIO_TOLERANCE, ZERO_TOLERANCE

REPORT_DIR = Path(workflow.basedir) / "workflow" / "report"
REPORT_CATEGORIES = {"scorecard": "1. Scorecard", "main": "2. Main-text figures",
                     "supplement": "3. Supplementary figures", "beyond": "4. Beyond the paper",
                     "tables": "5. Tables"}
# Figures beyond the paper, in the order of the stages that make them; others follow by name.
REPORT_BEYOND_ORDER = ["coherence", "virtual_z", "idle_model", "speed_limit", "speed_limit_map", "quantum_speed_limit", "robustness",
                       "rb_decays", "rb_budget", "rb_noise", "tuneup", "qpt_ptm", "qpt_budget", "inference",
                       "predictions", "sensitivity", "chip_map", "simultaneous_rb"]
REPORT_CAPTIONS = yaml.safe_load((REPORT_DIR / "captions.yaml").read_text())


report: "../report/workflow.rst"


def _declared(pattern, paths):
    """Names captured by ``pattern`` in ``paths``, first occurrence first."""
    names = []
    for p in map(str, paths):
        m = re.fullmatch(pattern, p)
        if m and m.group(1) not in names:
            names.append(m.group(1))
    return names


def _natural(text):
    return [int(t) if t.isdigit() else t for t in re.split(r"(\d+)", text)]


def figure_section(name):
    """main (fig<n>), supplement (figS<n>, figS<n>_...) or beyond (every other figure)."""
    if re.fullmatch(r"fig\d+", name):
        return "main"
    if re.fullmatch(r"figS\d+(_.+)?", name):
        return "supplement"
    return "beyond"


def figure_order(name):
    """Sort key: the paper's order, then the stage order of REPORT_BEYOND_ORDER, then by name."""
    section = ["main", "supplement", "beyond"].index(figure_section(name))
    if section < 2:
        return (section, _natural(name))
    rank = REPORT_BEYOND_ORDER.index(name) if name in REPORT_BEYOND_ORDER else len(REPORT_BEYOND_ORDER)
    return (section, [rank, *_natural(name)])


def _cfg(*path, default="?"):
    node = RUN
    for key in path:
        if not isinstance(node, dict) or key not in node:
            return default
        node = node[key]
    return node


def _num(x):
    return f"{x:g}" if isinstance(x, (int, float)) and not isinstance(x, bool) else str(x)


def _nums(xs):
    return ", ".join(_num(x) for x in xs) if isinstance(xs, (list, tuple)) else _num(xs)


def _span(xs):
    return f"{_num(min(xs))} to {_num(max(xs))}" if isinstance(xs, (list, tuple)) and xs else _num(xs)


def _noise(tau):
    if tau is None:
        return "quasi-static"
    if tau == "fitted":
        return "correlated, τ_c fitted to RB"
    return f"correlated, τ_c = {_num(tau)} µs"


def _times(*path):
    value = _cfg(*path, default=1)
    return value if isinstance(value, (int, float)) else 1


_RB_MAIN = globals().get("RB_MAIN_TG", "?")
CAPTION_VALUES = {
    "bias_points": _nums(_cfg("bias_points")), "gate_times": _nums(_cfg("gate_times_ns")),
    "levels": _num(_cfg("numerics", "levels")), "dt": _num(_cfg("numerics", "dt_ns")),
    "strobe_bias": _num(_cfg("stroboscopic", "bias_point")), "strobe_tg": _num(_cfg("stroboscopic", "tg_ns")),
    "strobe_tb": _num(_cfg("stroboscopic", "buffer_ns")), "strobe_pulses": _num(_cfg("stroboscopic", "n_pulses")),
    "strobe_parameters": _num(_cfg("stroboscopic", "pulse_parameters")),
    "phase_pi": _num(_cfg("stroboscopic", "phase_step_deg", "pi")),
    "phase_pi2": _num(_cfg("stroboscopic", "phase_step_deg", "pi/2")),
    "ls_pulses": _num(_cfg("landscape", "n_pulses")), "ls_phases": _num(_cfg("landscape", "n_phases")),
    "ls_nAm": _num(_cfg("landscape", "n_Am")), "ls_nfm": _num(_cfg("landscape", "n_fm")),
    "ls_Am_min": _num(_cfg("landscape", "Am_min")), "ls_Am_max": _num(_cfg("landscape", "Am_max")),
    "ls_fm_min": _num(_cfg("landscape", "fm_min_MHz")), "ls_fm_max": _num(_cfg("landscape", "fm_max_MHz")),
    "proc_phases": _num(_cfg("landscape", "measured_procedure", "n_phases")),
    "coh_points": _num(_cfg("decoherence", "coherence", "points")),
    "tau_qa": _noise(_cfg("decoherence", "correlation_time_us", "qa", default=None)),
    "tau_qb": _noise(_cfg("decoherence", "correlation_time_us", "qb", default=None)),
    "vz_nmax": _num(_cfg("decoherence", "virtual_z", "n_max")),
    "vz_scan_points": _num(_cfg("decoherence", "virtual_z", "coupling_scan", "points")),
    "idle_transmon": {"qa": "Q_a", "qb": "Q_b"}.get(_cfg("decoherence", "idling", "transmon"), "?"),
    "idle_points": _num(_cfg("decoherence", "idling", "points")),
    "idle_tmax": _num(_cfg("decoherence", "idling", "t_max_us")),
    "rb_main_tg": _num(_RB_MAIN), "rb_s4_tg": _nums(globals().get("RB_S4_TG", "?")),
    "rb_trains": _num(_cfg("rb", "trains")), "rb_randomisations": _num(_cfg("rb", "randomisations")),
    "rb_sequences": _num(_times("rb", "trains") * _times("rb", "randomisations")),
    "rb_span": _num(_cfg("rb", "span_us")), "rb_bootstrap": _num(_cfg("rb", "bootstrap_resamples")),
    "rb_target_eps": (f"{100 * _cfg('rb', 'noise_fit', 'target_eps'):g} %"
                      if isinstance(_cfg("rb", "noise_fit", "target_eps"), (int, float)) else "?"),
    "rb_noise_taus": _nums(_cfg("rb", "noise_fit", "correlation_times_us")),
    "qpt_tidle": _span(_cfg("qpt", "t_idle_us")), "qpt_tg": _nums(_cfg("qpt", "gate_times_ns")),
    "qpt_shots": _num(_cfg("qpt", "shots_per_sequence")),
    "qpt_sequences": _num(_times("qpt", "trains") * _times("qpt", "randomisations")),
    "qpt_heatmap": _num(_cfg("qpt", "heatmap_t_idle_us")),
    "qpt_budget_tg": _nums(_cfg("qpt", "budget", "gate_times_ns")),
    "inf_profile": str(_cfg("inference", "profile", "parameter")),
    "inf_observations": _num(len(_cfg("inference", "observations", default=[]))),
    "inf_draws": _num(_cfg("inference", "predictive", "draws")), "inf_tg": _num(_cfg("inference", "predictive", "tg_ns")),
    "inf_rb_sequences": _num(_cfg("inference", "predictive", "rb_sequences")),
    "sm_max_p2b": _num(_cfg("speed_map", "max_P2b")), "sm_max_err": _num(_cfg("speed_map", "max_gate_error")),
    "sm_delta_min": _num(_cfg("speed_map", "delta_MHz", "min")), "sm_delta_max": _num(_cfg("speed_map", "delta_MHz", "max")),
    "sm_tg_min": _num(_cfg("speed_map", "tg_ns", "min")), "sm_tg_max": _num(_cfg("speed_map", "tg_ns", "max")),
    "sm_bias": _num(_cfg("speed_map", "bias_point")), "sm_operating": _num(_cfg("speed_map", "operating_tg_ns")),
    "rob_bias": _num(_cfg("beyond", "bias_point")), "rob_delta": _num(_cfg("beyond", "delta_error_MHz")),
    "rob_amp_pct": (_num(100 * _cfg("beyond", "amplitude_error"))
                    if isinstance(_cfg("beyond", "amplitude_error"), (int, float)) else "?"),
    "rob_max_p2b": _num(_cfg("beyond", "max_P2b")),
    "rob_rate": _num(_cfg("beyond", "awg", "sample_rate_GSps", default=None)
                     or _cfg("pulses", "sample_rate_GSps")),
    "rob_bw": _num(_cfg("beyond", "awg", "bandwidth_MHz")),
    "rob_filter": str(_cfg("beyond", "awg", "filter")).replace("_", "-"),
    "rob_bits": "/".join(_num(b) for b in _cfg("beyond", "awg", "bits", default=["?"])),
    "qsl_tg_min": _num(_cfg("beyond", "bound", "tg_ns", "min")), "qsl_tg_max": _num(_cfg("beyond", "bound", "tg_ns", "max")),
    "qsl_tg_step": _num(_cfg("beyond", "bound", "tg_ns", "step")),
    "qsl_thresholds": _nums(_cfg("beyond", "bound", "thresholds")),
    "qsl_delta_min": _num(_cfg("beyond", "bound", "delta_MHz", "min")),
    "qsl_delta_max": _num(_cfg("beyond", "bound", "delta_MHz", "max")),
    "qsl_bound": _num(_cfg("optimal", "max_amplitude_MHz")),
    "ro_shots": _num(_cfg("readout", "shots")), "ro_tg": _num(_cfg("readout", "tg_ns")),
    "ro_bias": _num(_cfg("rb", "bias_point")),
    "ro_fraction_pct": (_num(100 * _cfg("readout", "tuneup_fraction"))
                        if isinstance(_cfg("readout", "tuneup_fraction"), (int, float)) else "?"),
}


class _KeepMissing(dict):
    def __missing__(self, key):
        return "{" + key + "}"


def fill(text, **extra):
    """``text`` with its {name} fields from CAPTION_VALUES (and ``extra``); unknown fields stay as they are."""
    return str(text).format_map(_KeepMissing({**CAPTION_VALUES, **extra}))


REPORT_FIGURES = sorted(_declared(r"results/figures/([^/]+)\.png", ALL_TARGETS), key=figure_order)


TABLE_FOLDERS = {"tables": "", "chip": "chip_"}  # results/<folder>/<name>.csv is report table <prefix><name>


def table_name(path):
    """Report name of a table file: results/tables/<name>.csv -> <name>, results/chip/<name>.csv -> chip_<name>."""
    folder, stem = Path(path).parent.name, Path(path).stem
    return TABLE_FOLDERS[folder] + stem


def tables_the_run_builds():
    """The tables (results/tables/*.csv, results/chip/*.csv) in ALL_TARGETS and those the rules making ALL_TARGETS
    read (their static inputs, transitively): every table `rule all` writes, and no optional stage's table.
    Returns {report name: path}."""
    producers = [r for r in workflow.rules if r.name != "all"]
    todo, seen, tables = [str(t) for t in ALL_TARGETS], set(), []
    pattern = rf"results/({'|'.join(TABLE_FOLDERS)})/[^/]+\.csv"
    while todo:
        path = todo.pop(0)
        if path in seen or not path.startswith("results/"):
            continue
        seen.add(path)
        if re.fullmatch(pattern, path) and path not in tables:
            tables.append(path)
        for r in producers:
            if not r.is_producer(path):
                continue
            wildcards = r.get_wildcards(path)
            for item in r.input:
                if isinstance(item, str):  # input functions are skipped
                    try:
                        todo.append(apply_wildcards(str(item), wildcards))
                    except Exception:  # a wildcard the output does not define
                        pass
    return {table_name(p): p for p in tables}


REPORT_TABLE_PATHS = tables_the_run_builds()
REPORT_TABLES = sorted(REPORT_TABLE_PATHS, key=lambda t: t != "scorecard")  # the scorecard first


def figure_entry(name):
    """The caption entry of a figure: its own, the Fig. S3 panel one, or None."""
    entries = REPORT_CAPTIONS.get("figures", {})
    if name in entries:
        return entries[name], {}
    m = re.fullmatch(r"figS3_bias(\d+)_tg([\d.]+)", name)
    if m and "figS3_panel" in entries:
        return entries["figS3_panel"], {"bias": m.group(1), "tg": m.group(2)}
    return None, {}


def _figure_info():
    info, count = {}, {}
    for name in REPORT_FIGURES:
        section = figure_section(name)
        count[section] = count.get(section, 0) + 1
        entry, extra = figure_entry(name)
        csv = next((c for c in (name, name.split("_")[0]) if f"results/figures/{c}.csv" in map(str, ALL_TARGETS)), None)
        if entry is None:
            caption = f"Figure {name} of the workflow (no caption written yet in workflow/report/captions.yaml)."
            label, shows = name, name.replace("_", " ")
        else:
            caption = fill(entry["caption"], **extra)
            label = fill(entry.get("label", name), **extra) if section != "beyond" else name
            shows = fill(entry.get("shows", ""), **extra)
        info[name] = {"category": REPORT_CATEGORIES[section], "caption": caption,
                      "data": f"results/figures/{csv}.csv" if csv else "",
                      "labels": {"#": f"{count[section]:02d}", "figure": label, "shows": shows}}
    return info


def _table_info():
    # Label names sort as they should be shown (the report lists labels in alphabetical order).
    info = {}
    entries = REPORT_CAPTIONS.get("tables", {})
    for i, name in enumerate(REPORT_TABLES, start=1):
        holds = fill(entries.get(name, f"table {name}"))
        info[name] = {"labels": {"#": f"{i:02d}", "file": f"{name}.csv", "holds": holds}, "holds": holds}
    return info


REPORT_FIGURE_INFO = _figure_info()
REPORT_TABLE_INFO = _table_info()


def _one_of(names):
    return "|".join(re.escape(n) for n in names) or "(?!)"


rule report_scorecard:
    input:
        table="results/tables/scorecard.csv",
        code=src("report/html"),
    output:
        report("results/report/scorecard.html", caption="../report/scorecard.rst",
               category=REPORT_CATEGORIES["scorecard"],
               labels={"file": "scorecard.html", "holds": "paper vs simulated, judged"}),
    params:
        ratio_tolerance=RATIO_TOLERANCE,
        zero_tolerance=ZERO_TOLERANCE,
        configfiles=configfiles_by_precedence(),
    log:
        "results/logs/report/scorecard.log",
    script:
        "../scripts/report_scorecard.py"


rule report_figure:
    input:
        "results/figures/{name}.png",
    output:
        report("results/report/figures/{name}.png", caption="../report/figure.rst",
               category=lambda wc: REPORT_FIGURE_INFO[wc.name]["category"],
               labels=lambda wc: REPORT_FIGURE_INFO[wc.name]["labels"]),
    wildcard_constraints:
        name=_one_of(REPORT_FIGURES),
    params:
        caption=lambda wc: REPORT_FIGURE_INFO[wc.name]["caption"],
        data=lambda wc: REPORT_FIGURE_INFO[wc.name]["data"],
    log:
        "results/logs/report/figures/{name}.log",
    shell:  # a shell job: a run: block would re-parse the workflow in a subprocess (seconds per job)
        "cp {input:q} {output:q} && echo 'copied {input} to {output}' > {log:q}"


rule report_table:
    input:
        lambda wc: REPORT_TABLE_PATHS[wc.table],
    output:
        report("results/report/tables/{table}.csv", caption="../report/table.rst",
               category=REPORT_CATEGORIES["tables"], labels=lambda wc: REPORT_TABLE_INFO[wc.table]["labels"]),
    wildcard_constraints:
        table=_one_of(REPORT_TABLES),
    params:
        holds=lambda wc: REPORT_TABLE_INFO[wc.table]["holds"],
    log:
        "results/logs/report/tables/{table}.log",
    shell:  # a shell job: a run: block would re-parse the workflow in a subprocess (seconds per job)
        "cp {input:q} {output:q} && echo 'copied {input} to {output}' > {log:q}"


localrules:
    report_scorecard,
    report_figure,
    report_table,


ALL_TARGETS.append("results/report/scorecard.html")
ALL_TARGETS.extend(expand("results/report/figures/{name}.png", name=REPORT_FIGURES))
ALL_TARGETS.extend(expand("results/report/tables/{table}.csv", table=REPORT_TABLES))
