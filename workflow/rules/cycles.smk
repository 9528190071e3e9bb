# Stage: cycles. Periodic orbits by shooting and pseudo-arclength continuation,
# Floquet multipliers, brute-force cross-checks (one job per gamma), the search for
# hidden oscillations (in chunks), Fig. amplituda.

BRUTE_POINTS = range(len(config["analysis"]["cycles"]["brute_force"]["gammas"]))
HIDDEN_CHUNKS = range(config["analysis"]["cycles"]["hidden"]["chunks"])


rule cycle_branch:
    output:
        branch=f"{RESULTS}/cycles/branch.csv",
        orbits=f"{RESULTS}/cycles/orbits.parquet",
        convergence=f"{RESULTS}/cycles/convergence.csv",
    log:
        f"{RESULTS}/logs/cycle_branch.log",
    benchmark:
        f"{RESULTS}/benchmarks/cycle_branch.tsv"
    priority: 1  # first when ready (it has no inputs): the long hidden-search chunks wait for its orbits
    params:
        config=view(
            "analysis.solver",
            "analysis.cycles",
            "analysis.stability.hopf.xtol",
            "analysis.stability.hopf.h_transversal",
            "analysis.stability.hopf.h_forms",
            "analysis.stability.residual_tol",
            "model",
        ),
        parameters=built(model__reading__deadband=["respected"]),
    script:
        "../scripts/cycle_branch.py"


rule brute_force:  # the brute-force cross-check of the amplitude, one point per gamma, in one job
    input:
        orbits=f"{RESULTS}/cycles/orbits.parquet",
    output:
        expand(f"{RESULTS}/cycles/brute_force/point_{{i}}.csv", i=BRUTE_POINTS),
    log:
        f"{RESULTS}/logs/brute_force.log",
    benchmark:
        f"{RESULTS}/benchmarks/brute_force.tsv"
    params:
        config=view("analysis.cycles.brute_force", "analysis.solver.state_scale", "model"),
        parameters=PARAMETERS,
    script:
        "../scripts/brute_force_point.py"


rule hidden_chunk:
    input:
        orbits=f"{RESULTS}/cycles/orbits.parquet",
    output:
        f"{RESULTS}/cycles/hidden/chunk_{{chunk}}.csv",
    log:
        f"{RESULTS}/logs/hidden_{{chunk}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/hidden_chunk_{{chunk}}.tsv"
    priority: 1  # the longest chain of the rebuild (cycle_branch -> chunks -> Fig. amplituda): started first
    params:
        config=view(
            "analysis.solver",
            "analysis.transients",
            "analysis.cycles.hidden",
            "analysis.stability.residual_tol",
            "model",
        ),
        parameters=built(model__reading__deadband=config["analysis"]["cycles"]["hidden"]["deadbands"]),
    script:
        "../scripts/hidden_chunk.py"


rule cycles_report:  # the section: amplitude curve, hidden search gathered, Figs. amplituda and cycle_B, macros
    input:
        branch=f"{RESULTS}/cycles/branch.csv",
        orbits=f"{RESULTS}/cycles/orbits.parquet",
        convergence=f"{RESULTS}/cycles/convergence.csv",
        brute=expand(f"{RESULTS}/cycles/brute_force/point_{{i}}.csv", i=BRUTE_POINTS),
        hidden=expand(f"{RESULTS}/cycles/hidden/chunk_{{chunk}}.csv", chunk=HIDDEN_CHUNKS),
        published="paper/published.yaml",  # the amplitude peak the definitions are compared with
    output:
        amplitude=f"{RESULTS}/cycles/amplitude.csv",
        runs=f"{RESULTS}/cycles/hidden_search_runs.csv",
        classes=f"{RESULTS}/cycles/hidden_search.csv",
        figure=figure("amplituda"),
        macros=f"{TEX}/macros_cycles.tex",
        hidden_table=f"{TEX}/hidden_search.tex",
        cycle_B=f"{RESULTS}/cycles/cycle_B.csv",
        cycle_B_figure=figure("cycle_B"),
        definitions=f"{RESULTS}/cycles/amplitude_definitions.csv",
        peaks=f"{RESULTS}/cycles/amplitude_peaks.csv",
        definitions_macros=f"{TEX}/macros_amplitude_definitions.tex",
    log:
        f"{RESULTS}/logs/cycles_report.log",
    benchmark:
        f"{RESULTS}/benchmarks/cycles_report.tsv"
    params:
        config=view("analysis.amplitude_definitions", "analysis.cycles.portrait", "analysis.solver", "model"),
        parameters=PARAMETERS,  # the stable cycle at point B is shot again (Fig. cycle_B)
        # point B of the paper's scenario (the published gamma of the cycle claim)
        gamma_B=lambda wc: next(c for c in _MANIFEST["claims"] if c["id"] == "cycle_B_stable")["check"]["args"]["gamma"],
    script:
        "../scripts/cycles_report.py"


rule amplitude:  # target: the amplitude curve (built with the rest of the section)
    input:
        rules.cycles_report.output.amplitude,


rule hidden_search:  # target: the gathered hidden search
    input:
        rules.cycles_report.output.runs,
        rules.cycles_report.output.classes,


rule fig_amplituda:  # target: Fig. amplituda
    input:
        rules.cycles_report.output.figure,


rule macros_cycles:  # target: the section's macros and the hidden-search table
    input:
        rules.cycles_report.output.macros,
        rules.cycles_report.output.hidden_table,


rule cycle_B:  # target: the stable cycle at point B and its figure
    input:
        rules.cycles_report.output.cycle_B,
        rules.cycles_report.output.cycle_B_figure,


rule fig_cycle_B:  # target: Fig. cycle_B
    input:
        rules.cycles_report.output.cycle_B_figure,


REPORT_INPUTS.extend([f"{FIG}/amplituda.pdf", f"{TEX}/macros_cycles.tex", f"{TEX}/hidden_search.tex"])
REPORT_INPUTS.append(f"{FIG}/cycle_B.pdf")
