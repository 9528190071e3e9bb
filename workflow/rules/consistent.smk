# Beyond the paper: the dimensionally consistent per-unit model beside the
# faithful reading. The analyses run for BOTH variants whatever model.variant is; the
# rest of the DAG follows model.variant through hpu.model.params.build_parameters.

CONSISTENT_TABLES = [
    "equilibria",
    "intervals",
    "spectra",
    "governor_scan",
    "parameters",
]


rule consistent_comparison:  # both variants compared, and the section's macros, table and figure
    output:
        **{name: f"{RESULTS}/comparison/{name}.csv" for name in CONSISTENT_TABLES},
        macros=f"{TEX}/macros_consistent.tex",
        table=f"{TEX}/consistent_parameters.tex",
        figure=figure("consistent_comparison"),
    log:
        f"{RESULTS}/logs/consistent_comparison.log",
    benchmark:
        f"{RESULTS}/benchmarks/consistent_comparison.tsv"
    params:
        # the analysis's keys, and the inputs its macros quote (hpu.report.consistent.report_macros)
        config=view(
            "parameters.consistent",
            "parameters.base.P_rated",
            "parameters.turbine.Q_nom",
            "parameters.turbine.k",
            *(f"parameters.generator.{k}" for k in ("U_nom", "f", "p", "E_r")),
            "analysis.consistent",
            "analysis.stability.hopf.xtol",
            "analysis.stability.residual_tol",
            "model",
        ),
        parameters=VARIANT_DIGESTS,  # both variants' Parameters and the consistent summary
    script:
        "../scripts/consistent_comparison.py"


rule consistent_tex:  # target: the section's macros and table (built with its figure)
    input:
        rules.consistent_comparison.output.macros,
        rules.consistent_comparison.output.table,


rule consistent_figure:  # target: Fig. consistent_comparison
    input:
        rules.consistent_comparison.output.figure,


REPORT_INPUTS.extend(
    [
        f"{TEX}/macros_consistent.tex",
        f"{TEX}/consistent_parameters.tex",
        f"{FIG}/consistent_comparison.pdf",
    ]
)
