# Fig. S3 leakage landscapes (one job per panel), the Wah-Wah optimiser, the optima table
# beside Table S3, the speed-limit figure, the measured maps' procedure (figure
# figS3_measured_procedure) and the stage's scorecard rows.

LANDSCAPE_CODE = src("control/landscape")
PANELS = [(b, f"{float(tg):g}", th) for b in BIAS_POINTS for tg in RUN["gate_times_ns"] for th in THETA_FILES]
PANEL_NAMES = [f"bias{b}_tg{tg}_{th}" for b, tg, th in PANELS]
FIGS3_MAIN = (1, 16.0)  # the paper's panels (b) and (d): bias point 1, t_g = 16 ns
FIGS3_PANELS = sorted({(b, float(tg)) for b, tg, _ in PANELS})
FIGS3_NAMES = ["figS3" if p == FIGS3_MAIN else f"figS3_bias{p[0]}_tg{p[1]:g}" for p in FIGS3_PANELS]
# the grid and the probe; landscape.measured_procedure is not a setting of the panels (no rerun when it changes)
LANDSCAPE_SETTINGS = {k: v for k, v in RUN["landscape"].items() if k != "measured_procedure"}
PROCEDURE = RUN["landscape"]["measured_procedure"]
PROCEDURE_PANEL = f"bias{FIGS3_MAIN[0]}_tg{FIGS3_MAIN[1]:g}"  # the measured maps: bias point 1, t_g = 16 ns


wildcard_constraints:
    tg=r"\d+(\.\d+)?",


rule landscape:
    input:
        device=RUN["device"],
        code=LANDSCAPE_CODE,
    output:
        "results/landscape/bias{bias}_tg{tg}_{theta}.npz",
    params:
        device=RUN["device"],
        overrides=RUN["device_overrides"],
        pulses={k: v for k, v in RUN["pulses"].items() if k != "table"},  # Table S3 is not used here
        numerics=RUN["numerics"],
        landscape=LANDSCAPE_SETTINGS,
        theta=lambda wc: THETA_FILES[wc.theta],
    log:
        "results/logs/landscape/bias{bias}_tg{tg}_{theta}.log",
    benchmark:
        "results/benchmarks/landscape_bias{bias}_tg{tg}_{theta}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/landscape.py"


rule landscape_optimum:
    input:
        landscape="results/landscape/bias{bias}_tg{tg}_{theta}.npz",
        code=src("control/design"),
    output:
        "results/landscape/optimum_bias{bias}_tg{tg}_{theta}.csv",
    params:
        device=RUN["device"],
        overrides=RUN["device_overrides"],
        pulses=RUN["pulses"],
        numerics=RUN["numerics"],
        landscape=LANDSCAPE_SETTINGS,
        theta=lambda wc: THETA_FILES[wc.theta],
    log:
        "results/logs/landscape_optimum/bias{bias}_tg{tg}_{theta}.log",
    benchmark:
        "results/benchmarks/landscape_optimum_bias{bias}_tg{tg}_{theta}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/landscape_optimum.py"


rule landscape_measured:
    input:
        landscape="results/landscape/bias{bias}_tg{tg}_{theta}.npz",
        device=RUN["device"],
        code=src("experiments/measured_landscape"),
    output:
        "results/landscape/measured_bias{bias}_tg{tg}_{theta}.npz",
    params:
        device=RUN["device"],
        overrides=RUN["device_overrides"],
        pulses={k: v for k, v in RUN["pulses"].items() if k != "table"},
        numerics=RUN["numerics"],
        landscape=LANDSCAPE_SETTINGS,
        procedure=PROCEDURE,
        theta=lambda wc: THETA_FILES[wc.theta],
    log:
        "results/logs/landscape_measured/bias{bias}_tg{tg}_{theta}.log",
    benchmark:
        "results/benchmarks/landscape_measured_bias{bias}_tg{tg}_{theta}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/landscape.py"


rule wahwah_optima:
    input:
        expand("results/landscape/optimum_{panel}.csv", panel=PANEL_NAMES),
    output:
        "results/tables/wahwah_optima.csv",
    log:
        "results/logs/wahwah_optima.log",
    script:
        "../scripts/concat_tables.py"


rule figS3:
    input:
        landscapes=expand("results/landscape/{panel}.npz", panel=PANEL_NAMES),
        optima="results/tables/wahwah_optima.csv",
        devices=expand("results/device/bias{bias}.json", bias=BIAS_POINTS),
        code=src("figures/landscape"),
    output:
        csv="results/figures/figS3.csv",
        pdf=expand("results/figures/{name}.pdf", name=FIGS3_NAMES),
        png=expand("results/figures/{name}.png", name=FIGS3_NAMES),
    params:
        panels=[(b, tg, THETA_FILES[th]) for b, tg, th in PANELS],
        figures=FIGS3_PANELS,
    log:
        "results/logs/figures/figS3.log",
    script:
        "../scripts/fig_landscape.py"


rule figS3_measured_procedure:
    input:
        landscapes=expand("results/landscape/{panel}_{theta}.npz", panel=PROCEDURE_PANEL, theta=THETA_FILES),
        measured=expand("results/landscape/measured_{panel}_{theta}.npz", panel=PROCEDURE_PANEL, theta=THETA_FILES),
        code=src("figures/landscape_procedure"),
    output:
        pdf="results/figures/figS3_measured_procedure.pdf",
        png="results/figures/figS3_measured_procedure.png",
        csv="results/figures/figS3_measured_procedure.csv",
    params:
        thetas=[THETA_FILES[th] for th in THETA_FILES],
        panel={"bias_point": FIGS3_MAIN[0], "tg_ns": FIGS3_MAIN[1]},
        procedure=PROCEDURE,
        table=[r for r in RUN["pulses"]["table"] if r["bias_point"] == FIGS3_MAIN[0]
               and float(r["tg_ns"]) == FIGS3_MAIN[1] and r["target"] == "qa" and r["envelope"] == "wahwah"],
    log:
        "results/logs/figures/figS3_measured_procedure.log",
    script:
        "../scripts/fig_landscape.py"


rule speed_limit:
    input:
        optima="results/tables/wahwah_optima.csv",
        devices=expand("results/device/bias{bias}.json", bias=BIAS_POINTS),
        code=src("figures/landscape"),
    output:
        pdf="results/figures/speed_limit.pdf",
        png="results/figures/speed_limit.png",
        csv="results/figures/speed_limit.csv",
    log:
        "results/logs/figures/speed_limit.log",
    script:
        "../scripts/fig_speed_limit.py"


rule scorecard_landscape:
    input:
        optima="results/tables/wahwah_optima.csv",
        code=src("report/scorecard"),
    output:
        "results/tables/scorecard/landscape.csv",
    log:
        "results/logs/scorecard/landscape.log",
    script:
        "../scripts/scorecard_landscape.py"


localrules:
    figS3,
    figS3_measured_procedure,
    speed_limit,
    wahwah_optima,
    scorecard_landscape,


SCORECARD_PARTS.append("results/tables/scorecard/landscape.csv")
ALL_TARGETS.extend(["results/tables/wahwah_optima.csv", *rules.figS3.output, *rules.speed_limit.output])
if PROCEDURE["enabled"] and FIGS3_MAIN in FIGS3_PANELS:  # the measured maps exist for that panel only
    ALL_TARGETS.extend(rules.figS3_measured_procedure.output)
