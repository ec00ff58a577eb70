# Figures: PDF + PNG + the tidy CSV of what is plotted. Figure code never simulates.


rule fig1:
    input:
        device=f"results/device/bias{RUN['stroboscopic']['bias_point']}.json",
        gates=f"results/gates/bias{RUN['stroboscopic']['bias_point']}.csv",
        code=src("control/gateset", "figures/fig1"),
    output:
        pdf="results/figures/fig1.pdf",
        png="results/figures/fig1.png",
        csv="results/figures/fig1.csv",
    params:
        tg_ns=RUN["stroboscopic"]["tg_ns"],
        parameters=RUN["stroboscopic"]["pulse_parameters"],
    log:
        "results/logs/figures/fig1.log",
    script:
        "../scripts/fig1.py"


STROBE_FIGURES = {"fig2": "pi", "figS2": "pi2"}  # figure -> theta of its pulse train


rule fig_strobe:
    input:
        data=lambda wc: f"results/strobe/{STROBE_FIGURES[wc.fig]}.csv",
        code=src("figures/strobe"),
    output:
        pdf="results/figures/{fig}.pdf",
        png="results/figures/{fig}.png",
        csv="results/figures/{fig}.csv",
    wildcard_constraints:
        fig="|".join(STROBE_FIGURES),
    params:
        theta=lambda wc: THETA_FILES[STROBE_FIGURES[wc.fig]],
        phase_step_deg=lambda wc: RUN["stroboscopic"]["phase_step_deg"][THETA_FILES[STROBE_FIGURES[wc.fig]]],
    log:
        "results/logs/figures/{fig}.log",
    script:
        "../scripts/fig_strobe.py"


localrules:
    fig1,
    fig_strobe,


ALL_TARGETS.extend(
    expand("results/figures/{fig}.{ext}", fig=["fig1", *STROBE_FIGURES], ext=["pdf", "png", "csv"])
)
