# Convergence by factors of 10 and 100 (hpu.analysis.convergence): each headline number
# recomputed with one solver setting times each factor of analysis.convergence (~20 s).

CONVERGENCE = f"{RESULTS}/convergence"


rule convergence:
    input:
        orbits=f"{RESULTS}/cycles/orbits.parquet",
        family=f"{RESULTS}/deadband/family.csv",
    output:
        table=f"{CONVERGENCE}/convergence.csv",
        tex=f"{TEX}/convergence_table.tex",
        macros=f"{TEX}/macros_convergence.tex",
    log:
        f"{RESULTS}/logs/convergence.log",
    benchmark:
        f"{RESULTS}/benchmarks/convergence.tsv"
    threads: 2
    params:
        config=view(
            "analysis.convergence",
            "analysis.stability.hopf",
            "analysis.stability.residual_tol",
            "analysis.solver",
            "analysis.cycles.hidden",
            "analysis.transients",
            "analysis.attribution",
            "analysis.deadband",
            "model",
        ),
        parameters=ATTRIBUTION_DIGESTS,  # the faithful and consistent base cases
        default=PARAMETERS,  # the Hopf points, the cycle and the hidden task (the active readings)
        # point B of the paper's scenario (the published gamma of the cycle claim)
        gamma=lambda wc: next(c for c in _MANIFEST["claims"] if c["id"] == "cycle_B_stable")["check"]["args"]["gamma"],
    script:
        "../scripts/convergence.py"


REPORT_INPUTS.extend(rules.convergence.output[1:])
