# The consistent model against ANDES (GENROU + HYGOV, EIG and TDS; Sec. "Against a standard
# power-system tool"), in `all`: one analysis job (EIG, TDS and the voltage step) and one job for the section's macros, tables and
# figures. Without ANDES (pip install andes, in the `test` extra; bash tools/setup.sh) they still run
# and write a status naming what is missing; the tool's presence is a param, so installing it re-runs them.

ANDES = f"{RESULTS}/andes"
ANDES_TEX = [
    f"{TEX}/macros_andes.tex",
    f"{TEX}/andes_comparison.tex",
    f"{TEX}/andes_mapping.tex",
]
ANDES_FIGURES = ["andes_swing", "andes_step"]
# the values the section reads besides the built Parameters: ANDES's bases (hpu.crosscheck.andes.mapping.base_values)
ANDES_VIEW = view(
    "parameters.base.P_rated",
    "parameters.generator.U_nom",
    "parameters.generator.f",
    "parameters.consistent",
    "model",
    "analysis.andes",
)
ANDES_TOOL = tool_status("andes")  # "available", or what is missing: installing it re-runs the rules


rule andes_crosscheck:
    output:
        meta=f"{ANDES}/meta.csv",
        mapping=f"{ANDES}/mapping.csv",
        pflow=f"{ANDES}/power_flow.csv",
        case=f"{ANDES}/case.csv",
        small_signal=f"{ANDES}/small_signal.csv",
        crossings=f"{ANDES}/crossings.csv",
        sensitivity=f"{ANDES}/governor_sensitivity.csv",
        step=f"{ANDES}/step.parquet",
        step_metrics=f"{ANDES}/step_metrics.csv",
    log:
        f"{RESULTS}/logs/andes_crosscheck.log",
    benchmark:
        f"{RESULTS}/benchmarks/andes_crosscheck.tsv"
    params:
        config=ANDES_VIEW,
        parameters=VARIANT_DIGESTS,  # the faithful and the consistent Parameters
        tool=ANDES_TOOL,
    script:
        "../scripts/andes_crosscheck.py"


rule andes_report:
    input:
        meta=rules.andes_crosscheck.output.meta,
        mapping=rules.andes_crosscheck.output.mapping,
        pflow=rules.andes_crosscheck.output.pflow,
        small_signal=rules.andes_crosscheck.output.small_signal,
        crossings=rules.andes_crosscheck.output.crossings,
        sensitivity=rules.andes_crosscheck.output.sensitivity,
        metrics=rules.andes_crosscheck.output.step_metrics,
        step=rules.andes_crosscheck.output.step,
    output:
        macros=ANDES_TEX[0],
        table=ANDES_TEX[1],
        mapping=ANDES_TEX[2],
        swing=figure("andes_swing"),
        step=figure("andes_step"),
    log:
        f"{RESULTS}/logs/andes_report.log",
    params:
        config=ANDES_VIEW,
        parameters=VARIANT_DIGESTS,  # the faithful and the consistent Parameters
        tool=ANDES_TOOL,
    script:
        "../scripts/andes_report.py"


rule andes_tex:  # target: the section's macros and tables (built with its figures)
    input:
        rules.andes_report.output.macros,
        rules.andes_report.output.table,
        rules.andes_report.output.mapping,


rule fig_andes:  # target: the two figures (built with the section's macros)
    input:
        rules.andes_report.output.swing,
        rules.andes_report.output.step,


rule andes:  # target: the section
    input:
        rules.andes_report.output,


REPORT_INPUTS.extend(ANDES_TEX)
REPORT_INPUTS.extend(f"{FIG}/{name}.pdf" for name in ANDES_FIGURES)
