"""The HTML report: the judged scorecard page, the report rules' coverage of the workflow's
figures and tables, and (when a run has built it) the report page itself."""

import re

import pandas as pd
import pytest

from conftest import ROOT
from wahwah.report.html import (AGREES, CONSUMED, DISAGREES, NOT_JUDGED, SIMULATED_ONLY, judge, judge_row,
                                paper_intervals, scorecard_html)


def card(*rows, consumed=True):
    cols = ["quantity", "paper_value", "simulated_value", "unit", "source"] + (["consumed_by_fit"] if consumed else [])
    return pd.DataFrame([r + ("",) * (len(cols) - len(r)) for r in rows], columns=cols)


# ---- the tolerance rule, row by row

@pytest.mark.parametrize("paper,simulated,status,shown", [
    (2.0, 2.9, AGREES, "× 1.45"), (2.0, 3.1, DISAGREES, "× 1.55"), (2.0, 1.4, AGREES, "× 0.7"),
    (2.0, 1.3, DISAGREES, "× 0.65"), (-60.0, -60.0, AGREES, "× 1"), (0.004, 0.006005, DISAGREES, "× 1.501")])
def test_ratio_within_a_factor_of_1_5(paper, simulated, status, shown):
    res = judge_row("T2 echo", paper, simulated, "us")
    assert res["comparison_kind"] == "ratio" and res["status"] == status and res["comparison"] == shown


def test_paper_zero_compares_the_difference_against_the_unit_tolerance():
    assert judge_row("final P2b", 0.0, 0.0073, "1") | {"note": ""} == {
        "comparison_kind": "difference", "comparison": "Δ = +0.0073", "tolerance": "|Δ| ≤ 0.01",
        "status": AGREES, "note": ""}
    assert judge_row("final P2b", 0.0, 0.029, "1")["status"] == DISAGREES
    assert judge_row("a phase", 0.0, 0.5, "deg")["status"] == NOT_JUDGED  # no tolerance for degrees


def test_opposite_signs_disagree_on_the_difference():
    res = judge_row("beta of qb drag pi", -0.1, 0.26, "ns")
    assert res["comparison_kind"] == "difference" and res["status"] == DISAGREES
    assert res["comparison"] == "Δ = +0.36" and "sign" in res["note"]


def test_intercept_is_judged_on_the_paper_interval_widened_by_the_simulated_one():
    inside = judge_row("EPS intercept at t_s = 0", -0.0006, -0.0003, "1", interval=(-0.0015, 0.0003))
    assert inside["comparison_kind"] == "difference" and inside["status"] == AGREES
    outside = judge_row("EPS intercept at t_s = 0", -0.0007, 0.0005, "1", interval=(-0.0016, 0.0002))
    assert outside["status"] == DISAGREES
    widened = judge_row("EPS intercept at t_s = 0", -0.0007, 0.0005, "1", interval=(-0.0016, 0.0002),
                        simulated_half_width=0.0004)
    assert widened["status"] == AGREES
    assert judge_row("EPS intercept at t_s = 0", -0.0007, 0.0005, "1")["status"] == NOT_JUDGED


def test_intervals_from_half_width_rows_plus_minus_and_percent_ranges():
    frame = card(("intercept at t_s = 0, Qb", -0.0006, -0.0003, "1", "Fig. 3 caption"),
                 ("... its 95 % half-width, Qb", 0.0009, 0.0006, "1", "Fig. 3 caption"),
                 ("asymptote A", 0.5, 0.48, "1", "supplement, RB (0.50 +- 0.05)"),
                 ("alternating EPS", 0.009, 0.0108, "1", "abstract: 0.8-1.0 %"),
                 ("T2 echo", 1.4, 1.38, "us", "Table S2"))
    iv = paper_intervals(frame)
    assert iv.loc[0, ["paper_low", "paper_high", "simulated_half_width"]].tolist() == pytest.approx([-0.0015, 0.0003, 0.0006])
    assert iv.loc[2, ["paper_low", "paper_high"]].tolist() == pytest.approx([0.45, 0.55])
    assert iv.loc[3, ["paper_low", "paper_high"]].tolist() == pytest.approx([0.008, 0.010])
    assert iv.loc[4, ["paper_low", "paper_high"]].isna().all()
    j = judge(frame)
    assert j.status.tolist() == [AGREES, NOT_JUDGED, AGREES, DISAGREES, AGREES]
    assert "interval of the row above" in j.note[1]


def test_consumed_rows_are_marked_and_never_agree():
    frame = card(("minimal EPS Qb", 0.004, 0.004008, "1", "Fig. 3", "decoherence.correlation_time_us.qb"),
                 ("minimal EPS Qa", 0.004, 0.0045, "1", "Fig. 3", ""),
                 ("tau_c (fitted)", None, 1.03, "us", "fit"))
    j = judge(frame)
    assert j.status.tolist() == [CONSUMED, AGREES, SIMULATED_ONLY]
    assert j.comparison[0] == "× 1.002"  # still compared
    assert j.note[0] == "consumed by fit (not a prediction): decoherence.correlation_time_us.qb"
    assert (judge(card(("T2", 1.0, 1.1, "us", "S2"), consumed=False)).status == AGREES).all()


# ---- the page

def test_page_marks_rows_and_states_the_rule():
    frame = card(("T2 echo Qb", 1.4, 1.38, "us", "Table S2"),
                 ("beta <qb> & drag", 0.7, 0.26, "ns", "Table S3"),
                 ("minimal EPS Qb", 0.004, 0.004008, "1", "Fig. 3", "decoherence.correlation_time_us.qb"),
                 ("final P2b (large)", None, 0.5, "1", "Fig. S2"))
    page = scorecard_html(frame)
    assert page.startswith("<!doctype html>") and page.rstrip().endswith("</html>")
    assert "<script" not in page and "http" not in page  # self-contained
    rows = re.findall(r"<tr class='([\w-]+)' id='row-(\d+)'>(.*?)</tr>", page)
    assert [(c, n) for c, n, _ in rows] == [("agrees", "1"), ("disagrees", "2"), ("consumed-by-fit", "3"),
                                           ("simulated-only", "4")]
    assert "× 0.9857" in rows[0][2] and "✓" in rows[0][2]
    assert "✗ beyond tolerance" in rows[1][2] and "beta &lt;qb&gt; &amp; drag" in rows[1][2]
    assert "consumed by fit (not a prediction)" in rows[2][2] and "correlation_time_us.qb" in rows[2][2]
    assert "1 agrees" in page and "1 beyond tolerance" in page and "1 consumed by fit" in page
    assert "factor 1.5" in page and "0.8-1.0 %" in page  # the rule, on the page
    assert "factor 2" in scorecard_html(frame, ratio_tolerance=2.0)


def test_the_unexplained_headline_rows_carry_the_adequacy_studys_explanation():
    """The alternating-DRAG and Wah-Wah QPT rows of the main t_g say what the adequacy study found; the page shows it."""
    from wahwah.report.scorecard import with_explanations

    frame = with_explanations(card(("alternating-RB EPS of Qb with Qa DRAG, tg = 16 ns (shortest t_s = 72 ns)",
                                    0.05, 0.119, "1", "Fig. 3"),
                                   ("alternating-RB EPS of Qb with Qa DRAG, tg = 20 ns (shortest t_s = 88 ns)",
                                    None, 0.029, "1", "Fig. S4"),
                                   ("T2 echo Qb", 1.4, 1.38, "us", "Table S2")))
    assert [bool(e) for e in frame.explanation] == [True, False, False]
    assert "model_comparison" in frame.explanation[0]
    rows = re.findall(r"<tr class='[\w-]+' id='row-\d+'>(.*?)</tr>", scorecard_html(frame))
    assert "not explained" in rows[0] and "not explained" not in rows[1] + rows[2]


def test_the_run_scorecard_renders():
    path = ROOT / "results/tables/scorecard.csv"
    if not path.exists():
        pytest.skip("no results/tables/scorecard.csv (run the workflow)")
    frame = pd.read_csv(path)
    j = judge(frame)
    assert len(j) == len(frame) and (j.status != "").all()
    page = scorecard_html(frame)
    assert page.count("<tr class=") == len(frame)


# ---- the report rules against the workflow's declared outputs (dry-run DAG, no jobs run)

@pytest.fixture(scope="module")
def workflow_globals(tmp_path_factory):
    from snakemake.api import SnakemakeApi
    from snakemake.settings.enums import Quietness
    from snakemake.settings.types import ConfigSettings, DAGSettings, OutputSettings, ResourceSettings

    from smoke import copy_workflow

    work = copy_workflow(tmp_path_factory.mktemp("report"))
    with SnakemakeApi(OutputSettings(quiet={Quietness.ALL})) as api:
        wf = api.workflow(resource_settings=ResourceSettings(cores=1), config_settings=ConfigSettings(),
                          snakefile=work / "Snakefile", workdir=work)
        dag = wf.dag(DAGSettings())
        dag.execute_workflow(executor="dryrun")
        g = wf._workflow.globals
        jobs = {(job.rule.name, str(f)) for job in wf._workflow.dag.jobs for f in job.output}
    return g, jobs


def test_report_copies_every_declared_figure_and_table(workflow_globals):
    g, jobs = workflow_globals
    targets = [str(t) for t in g["ALL_TARGETS"]]
    figures = {m[1] for t in targets if (m := re.fullmatch(r"results/figures/([^/]+)\.png", t))}
    tables = {m[1] for t in targets if (m := re.fullmatch(r"results/tables/([^/]+)\.csv", t))}
    assert {"fig1", "fig2", "fig3", "figS2", "figS3", "figS4", "coherence"} <= figures
    assert {"scorecard", "gates"} <= tables
    for name in figures:
        assert f"results/report/figures/{name}.png" in targets
        assert ("report_figure", f"results/report/figures/{name}.png") in jobs, name
    for name in tables:
        assert ("report_table", f"results/report/tables/{name}.csv") in jobs, name
    assert ("report_scorecard", "results/report/scorecard.html") in jobs
    assert "results/report/scorecard.html" in targets


def test_figures_are_in_paper_order_with_real_captions(workflow_globals):
    g, _ = workflow_globals
    info = g["REPORT"].figure_info
    by_category = {}
    for name, i in info.items():
        by_category.setdefault(i["category"], []).append((i["labels"]["#"], name))
    order = {c: [n for _, n in sorted(v)] for c, v in by_category.items()}
    cats = g["REPORT_CATEGORIES"]
    assert sorted(by_category) == [cats[k] for k in ("main", "supplement", "beyond") if cats[k] in by_category]
    assert min(cats.values()) == cats["scorecard"]  # the scorecard's category sorts first
    main = order[cats["main"]]
    assert main[:3] == ["fig1", "fig2", "fig3"] and main == sorted(main, key=lambda n: int(n[3:]))
    supp = order[cats["supplement"]]
    assert supp[:2] == ["figS2", "figS3"] and supp.index("figS4") > max(
        supp.index(n) for n in supp if n.startswith("figS3"))
    for name, i in info.items():
        assert "no caption written yet" not in i["caption"], f"{name}: add a caption to workflow/report/captions.yaml"
        assert not re.search(r"\{\w+\}|\?", i["caption"]), f"{name}: unresolved field in {i['caption']!r}"
        assert len(re.findall(r"[.!?](\s|$)", i["caption"].split("\n\n")[0])) >= 2, name  # 2-4 sentences
    labels = [tuple(i["labels"]) for i in info.values()]
    assert set(labels) == {("#", "figure", "shows")}


def _rst_to_html(text):
    from docutils.core import publish_parts

    body = publish_parts(text, writer="html", settings_overrides={"report_level": 2, "halt_level": 2})["html_body"]
    assert "system-message" not in body
    return body


def test_captions_render_as_rst(tmp_path):
    """Every caption, the caption templates and the landing text are valid reStructuredText after the Jinja
    step (as `snakemake --report` renders them)."""
    import yaml
    from jinja2 import Environment

    captions = yaml.safe_load((ROOT / "workflow/report/captions.yaml").read_text())
    for name, entry in captions["figures"].items():
        text = entry["caption"].format_map(type("Keep", (dict,), {"__missing__": lambda s, k: "1"})())
        body = _rst_to_html(text)
        assert body.count("<p>") == 1 and "<ol" not in body and "<ul" not in body, name  # one plain paragraph
    env = Environment(trim_blocks=True, lstrip_blocks=True)  # Snakemake's settings
    params = type("P", (), {"caption": "A caption. Two sentences.", "data": "results/figures/fig2.csv",
                            "holds": "what it holds", "ratio_tolerance": 1.5, "zero_tolerance": {"1": 0.01},
                            "configfiles": ["config/config.yaml"]})
    sm = type("S", (), {"params": params, "wildcards": type("W", (), {"name": "fig2", "table": "gates"}),
                        "config": {"bias_points": [1], "gate_times_ns": [16]}})
    for rst in ("figure", "table", "scorecard"):
        out = env.from_string((ROOT / f"workflow/report/{rst}.rst").read_text()).render(snakemake=sm)
        assert "{{" not in out and "{%" not in out
        _rst_to_html(out)
    figure = _rst_to_html(env.from_string((ROOT / "workflow/report/figure.rst").read_text()).render(snakemake=sm))
    assert "fig2.pdf" in figure and "the plotted data:" in figure and "results/figures/fig2.csv" in figure
    page = tmp_path / "scorecard.html"
    page.write_text(scorecard_html(card(("T2", 1.0, 1.1, "us", "S2"), ("beta", 0.7, 0.2, "ns", "S3"))))
    record = type("F", (), {"target": "scorecard.html", "path": page})
    links = "".join(f"\n.. _{c}: javascript:void(0)" for c in (
        "1. Scorecard", "2. Main-text figures", "3. Supplementary figures", "4. Beyond the paper", "5. Tables"))
    landing = env.from_string((ROOT / "workflow/report/workflow.rst").read_text() + links).render(
        snakemake=sm, files=[record], categories={})
    html_out = _rst_to_html(landing)
    assert "2 rows:" in html_out and "1 beyond tolerance" in html_out and "1 agrees" in html_out


# ---- the page a run built

def test_built_report_shows_every_figure_and_the_scorecard():
    report = ROOT / "results/report.html"
    if not report.exists():
        pytest.skip("no results/report.html (snakemake --report results/report.html)")
    page = report.read_text(encoding="utf-8", errors="replace")
    copies = [p for p in sorted((ROOT / "results/report/figures").glob("*.png"))
              if p.stat().st_mtime <= report.stat().st_mtime]  # the copies the report could have seen
    assert copies
    for png in copies:
        assert f"results/report/figures/{png.name}" in page, png.stem
    assert "results/report/scorecard.html" in page and "1. Scorecard" in page


# ---- what the report holds (wahwah.report.contents), without a workflow

def test_figures_sort_in_paper_order_then_by_stage():
    from wahwah.report.contents import figure_order, figure_section

    names = ["coherence", "figS10", "zeta", "fig3", "figS3_bias2_tg20", "figS2", "fig10", "figS3", "chip_map", "fig1"]
    assert sorted(names, key=figure_order) == ["fig1", "fig3", "fig10", "figS2", "figS3", "figS3_bias2_tg20",
                                               "figS10", "coherence", "chip_map", "zeta"]
    assert [figure_section(n) for n in ("fig2", "figS4_qa", "fig2b", "figSx")] == [
        "main", "supplement", "beyond", "beyond"]


def test_caption_values_follow_the_config_and_mark_missing_keys():
    from wahwah.report.contents import caption_values, fill

    run = {"bias_points": [1, 2], "gate_times_ns": [16, 20.5], "rb": {"trains": 3, "randomisations": 4,
                                                                     "noise_fit": {"target_eps": 0.004}},
           "decoherence": {"correlation_time_us": {"qa": None, "qb": "fitted"}}, "qpt": {"t_idle_us": [0.5, 0.0, 2]},
           "beyond": {"amplitude_error": 0.02, "awg": {"sample_rate_GSps": None}}, "pulses": {"sample_rate_GSps": 1.2}}
    v = caption_values(run, rb_main_tg=16.0, rb_s4_tg=[16, 24])
    assert v["bias_points"] == "1, 2" and v["gate_times"] == "16, 20.5" and v["rb_main_tg"] == "16"
    assert v["rb_s4_tg"] == "16, 24" and v["rb_sequences"] == "12" and v["rb_target_eps"] == "0.4 %"
    assert v["tau_qa"] == "quasi-static" and v["tau_qb"] == "correlated, τ_c fitted to RB"
    assert v["qpt_tidle"] == "0 to 2" and v["rob_amp_pct"] == "2" and v["rob_rate"] == "1.2"
    assert v["levels"] == "?" and v["qpt_sequences"] == "1"  # a missing key shows as ?, a missing count as 1
    assert fill("{bias_points} at {tg} ns, {unknown}", v, tg=16) == "1, 2 at 16 ns, {unknown}"


class _Rule:
    """A stand-in for a Snakemake rule: one output pattern (its only product), static inputs."""

    def __init__(self, name, output, inputs):
        self.name, self.output, self.input = name, output, inputs
        self.pattern = re.compile(re.sub(r"\\\{(\w+)\\\}", r"(?P<\1>[^/]+)", re.escape(output)) + "$")

    def products(self):
        return [type("Product", (), {"regex": lambda _: self.pattern})()]

    def get_wildcards(self, path):
        return self.pattern.match(path).groupdict()


def test_tables_are_those_the_targets_read_transitively():
    from wahwah.report.contents import report_contents

    rules = [_Rule("all", "", ["results/tables/unused.csv"]),
             _Rule("figure", "results/figures/fig{n}.png", ["results/tables/gates.csv", "results/x/{n}.npz",
                                                           lambda wc: "results/tables/by_function.csv"]),
             _Rule("gates", "results/tables/gates.csv", ["results/chip/collisions.csv", "results/{missing}.csv"]),
             _Rule("chip", "results/chip/collisions.csv", ["config/devices/chip.yaml"]),
             _Rule("score", "results/tables/scorecard.csv", [])]
    targets = ["results/figures/fig2.png", "results/figures/fig2.csv", "results/figures/coherence.png",
               "results/figures/fig1.png", "results/tables/scorecard.csv"]
    captions = {"figures": {"fig2": {"label": "Fig. 2", "shows": "at {bias_points}", "caption": "Two. {levels}."}},
                "tables": {"gates": "gates at {bias_points}"}}
    r = report_contents(targets, rules, {"bias_points": [1], "numerics": {"levels": 4}}, captions)
    assert r.figures == ["fig1", "fig2", "coherence"]
    assert r.table_paths == {"scorecard": "results/tables/scorecard.csv", "gates": "results/tables/gates.csv",
                             "chip_collisions": "results/chip/collisions.csv"}
    assert r.tables == ["scorecard", "gates", "chip_collisions"]  # the scorecard first, then in the order found
    fig2 = r.figure_info["fig2"]
    assert fig2["caption"] == "Two. 4." and fig2["data"] == "results/figures/fig2.csv"
    assert fig2["labels"] == {"#": "02", "figure": "Fig. 2", "shows": "at 1"}
    assert r.figure_info["coherence"]["labels"]["#"] == "01" and r.figure_info["coherence"]["category"] == (
        "4. Beyond the paper")
    assert "no caption written yet" in r.figure_info["fig1"]["caption"] and r.figure_info["fig1"]["data"] == ""
    assert r.table_info["gates"]["holds"] == "gates at 1" and r.table_info["chip_collisions"]["holds"] == (
        "table chip_collisions")
    assert [r.table_info[t]["labels"]["#"] for t in r.tables] == ["01", "02", "03"]


def test_the_fig_s3_panels_share_one_caption():
    from wahwah.report.contents import figure_info, one_of

    captions = {"figures": {"figS3_panel": {"label": "Fig. S3 ({bias}, {tg} ns)", "caption": "Panel {bias}."}}}
    info = figure_info(["figS3_bias2_tg20"], ["results/figures/figS3.csv"], captions, {})
    assert info["figS3_bias2_tg20"]["caption"] == "Panel 2." and info["figS3_bias2_tg20"]["data"] == (
        "results/figures/figS3.csv")
    assert info["figS3_bias2_tg20"]["labels"]["figure"] == "Fig. S3 (2, 20 ns)"
    assert re.fullmatch(one_of(["a.b", "c"]), "a.b") and not re.fullmatch(one_of(["a.b"]), "axb")
    assert not re.fullmatch(one_of([]), "")
