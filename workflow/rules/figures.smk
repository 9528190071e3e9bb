# Figures of the report that are not figures of the paper (report stage).


rule fig_cycle_B:
    input:
        orbits=f"{RESULTS}/cycles/orbits.parquet",
    output:
        figure("cycle_B"),
    log:
        f"{RESULTS}/logs/fig_cycle_B.log",
    params:
        config=view("analysis.solver", "model"),
        parameters=PARAMETERS,
        # point B of the paper's scenario (the published gamma of the cycle claim)
        gamma=lambda wc: next(c for c in _MANIFEST["claims"] if c["id"] == "cycle_B_stable")["check"]["args"]["gamma"],
    script:
        "../scripts/fig_cycle_B.py"


REPORT_INPUTS.append(f"{FIG}/cycle_B.pdf")
