# Which change of the consistent mapping (hpu.model.consistent.CHANGES)
# creates or removes the instability window; each change alone, applied to the faithful
# model and removed from the consistent one, and each reading switched on both (~10 s);
# then the changes that remove the window, over the governor box of (T_c, sigma) (~10 s).

ATTRIBUTION = f"{RESULTS}/attribution"


rule attribution:  # every case, and the section's macros, table and figure
    output:
        attribution=f"{ATTRIBUTION}/attribution.csv",
        box=f"{ATTRIBUTION}/governor_box.csv",
        macros=f"{TEX}/macros_attribution.tex",
        table=f"{TEX}/attribution_table.tex",
        box_table=f"{TEX}/attribution_box_table.tex",
        figure=figure("attribution"),
    log:
        f"{RESULTS}/logs/attribution.log",
    benchmark:
        f"{RESULTS}/benchmarks/attribution.tsv"
    params:
        config=view(
            "analysis.attribution",
            "analysis.codim2.uncertainty",
            "analysis.stability.hopf.xtol",
            "analysis.stability.hopf.h_transversal",
            "analysis.stability.hopf.h_forms",
            "analysis.stability.residual_tol",
            "model",
        ),
        parameters=ATTRIBUTION_DIGESTS,  # what the Parameters of every case are built from
    script:
        "../scripts/attribution.py"


rule attribution_tex:  # target: the section's macros and table (built with its figure)
    input:
        rules.attribution.output.macros,
        rules.attribution.output.table,
        rules.attribution.output.box_table,


rule fig_attribution:  # target: Fig. attribution
    input:
        rules.attribution.output.figure,


REPORT_INPUTS.extend(
    [
        f"{TEX}/macros_attribution.tex",
        f"{TEX}/attribution_table.tex",
        f"{TEX}/attribution_box_table.tex",
        f"{FIG}/attribution.pdf",
    ]
)
