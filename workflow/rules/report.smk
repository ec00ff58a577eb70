# HTML report (`snakemake --report results/report.html`): the judged scorecard first, then every
# figure in paper order (main text, supplement, beyond the paper), then every table to download.
# Generic over what the stages declare, so new figures and tables join by themselves: figures
# are the results/figures/<name>.png in ALL_TARGETS, tables the results/tables/<name>.csv in
# ALL_TARGETS or read by the rules that make ALL_TARGETS (tables_the_run_builds). The stage
# rules stay untouched: small local copy rules flag the copies under results/report/ for the
# report. Captions: workflow/report/ (captions.yaml; *.rst templates; style.css). The library computes
# what the report holds (wahwah.report.contents); this file only declares the rules.
# Include this file after every stage (it reads ALL_TARGETS at parse time).
import yaml
from wahwah.report.contents import CATEGORIES as REPORT_CATEGORIES, docs_link, one_of, report_contents
from wahwah.report.html import RATIO_TOLERANCE, ZERO_TOLERANCE

REPORT_DIR = Path(workflow.basedir) / "workflow" / "report"
# Figures (paper order), tables (the scorecard first), captions filled with the run's numbers:
# wahwah.report.contents.
REPORT = report_contents(ALL_TARGETS, workflow.rules, RUN, yaml.safe_load((REPORT_DIR / "captions.yaml").read_text()),
                         rb_main_tg=globals().get("RB_MAIN_TG", "?"), rb_s4_tg=globals().get("RB_S4_TG", "?"))


report: "../report/workflow.rst"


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
        docs=docs_link("scorecard"),
    log:
        "results/logs/report/scorecard.log",
    script:
        "../scripts/report_scorecard.py"


rule report_figure:
    input:
        "results/figures/{name}.png",
    output:
        report("results/report/figures/{name}.png", caption="../report/figure.rst",
               category=lambda wc: REPORT.figure_info[wc.name]["category"],
               labels=lambda wc: REPORT.figure_info[wc.name]["labels"]),
    wildcard_constraints:
        name=one_of(REPORT.figures),
    params:
        caption=lambda wc: REPORT.figure_info[wc.name]["caption"],
        data=lambda wc: REPORT.figure_info[wc.name]["data"],
        docs=lambda wc: REPORT.figure_info[wc.name]["docs"],  # its docs page (wahwah.report.contents.docs_link)
    log:
        "results/logs/report/figures/{name}.log",
    shell:  # a shell job: a run: block would re-parse the workflow in a subprocess (seconds per job)
        "cp {input:q} {output:q} && echo 'copied {input} to {output}' > {log:q}"


rule report_table:
    input:
        lambda wc: REPORT.table_paths[wc.table],
    output:
        report("results/report/tables/{table}.csv", caption="../report/table.rst",
               category=REPORT_CATEGORIES["tables"], labels=lambda wc: REPORT.table_info[wc.table]["labels"]),
    wildcard_constraints:
        table=one_of(REPORT.tables),
    params:
        holds=lambda wc: REPORT.table_info[wc.table]["holds"],
        docs=lambda wc: REPORT.table_info[wc.table]["docs"],
    log:
        "results/logs/report/tables/{table}.log",
    shell:  # a shell job: a run: block would re-parse the workflow in a subprocess (seconds per job)
        "cp {input:q} {output:q} && echo 'copied {input} to {output}' > {log:q}"


localrules:
    report_scorecard,
    report_figure,
    report_table,


ALL_TARGETS.append("results/report/scorecard.html")
ALL_TARGETS.extend(expand("results/report/figures/{name}.png", name=REPORT.figures))
ALL_TARGETS.extend(expand("results/report/tables/{table}.csv", table=REPORT.tables))
