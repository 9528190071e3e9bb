# The Hopf boundary as a continued curve in (gamma, T_c) and (gamma, sigma),
# pseudo-arclength on the extended Hopf system (hpu.analysis.codim2), for the readings of
# analysis.codim2 (~1 min), and AUTO-07p's continuation of the same curves (codim2_auto07p).

CODIM2 = f"{RESULTS}/codim2"


rule codim2:  # the continued Hopf curves, and the section's macros, figure and uncertainty table
    input:
        ends=f"{RESULTS}/uncertainty/ends.csv",
        digits=f"{RESULTS}/uncertainty/digits.csv",  # the printed inputs -+ half a unit of their last digit
        governor_box=f"{RESULTS}/attribution/governor_box.csv",  # T_c and sigma varied together
    output:
        curves=f"{CODIM2}/curves.csv",
        events=f"{CODIM2}/events.csv",
        macros=f"{TEX}/macros_codim2.tex",
        figure=figure("codim2"),
        uncertainty_table=f"{TEX}/uncertainty_table.tex",
        uncertainty_macros=f"{TEX}/macros_uncertainty.tex",
        digits_table=f"{TEX}/digits_table.tex",
    log:
        f"{RESULTS}/logs/codim2.log",
    benchmark:
        f"{RESULTS}/benchmarks/codim2.tsv"
    params:
        config=view(
            "analysis.codim2",
            "analysis.stability.hopf.xtol",
            "analysis.stability.hopf.h_transversal",
            "analysis.stability.hopf.h_forms",
            "analysis.stability.residual_tol",
            "analysis.uncertainty",
            "model",
        ),
        parameters=built_cases(config["analysis"]["codim2"]["readings"]),
    script:
        "../scripts/codim2.py"


rule codim2_tex:  # target: the section's macros (built with its figure)
    input:
        rules.codim2.output.macros,


rule fig_codim2:  # target: Fig. codim2
    input:
        rules.codim2.output.figure,


rule uncertainty_tex:  # target: the uncertainty table and macros
    input:
        rules.codim2.output.uncertainty_table,
        rules.codim2.output.uncertainty_macros,
        rules.codim2.output.digits_table,


REPORT_INPUTS.extend([f"{TEX}/macros_codim2.tex", f"{FIG}/codim2.pdf"])
REPORT_INPUTS.extend([f"{TEX}/uncertainty_table.tex", f"{TEX}/macros_uncertainty.tex", f"{TEX}/digits_table.tex"])


# AUTO-07p's two-parameter continuation of the same curves (~1 min; needs AUTO-07p and gfortran, else
# its macros name what is missing): the table and the macros of the codim-2 section, one job
rule codim2_auto07p:
    output:
        table=f"{CODIM2}/auto07p.csv",
        macros=f"{TEX}/macros_codim2_auto07p.tex",
    log:
        f"{RESULTS}/logs/codim2_auto07p.log",
    benchmark:
        f"{RESULTS}/benchmarks/codim2_auto07p.tsv"
    params:
        config=view(
            "analysis.codim2",
            "analysis.stability.hopf.xtol",
            "analysis.stability.hopf.h_transversal",
            "analysis.stability.hopf.h_forms",
            "analysis.stability.residual_tol",
            "model",
            *(
                f"analysis.auto07p.{k}"
                for k in (
                    "ntst",
                    "ncol",
                    "eps",
                    "epss",
                    "ds_equilibria",
                    "ds_cycles",
                    "dsmax_cycles",
                    "nmx_cycles",
                    "ds_min",
                    "nmx_equilibria",
                    "stop_margin",
                    "start_margin",
                    "ptp_refine",
                    "hopf_curve",
                )
            ),
        ),
        parameters=built_cases(config["analysis"]["codim2"]["readings"]),
        tool=tool_status("auto07p"),  # "available", or what is missing: installing it re-runs the rule
    script:
        "../scripts/codim2_auto07p.py"


REPORT_INPUTS.append(rules.codim2_auto07p.output.macros)
