# Figures of the report that are not figures of the paper (report stage).


rule cycle_B:
    input:
        orbits=f"{RESULTS}/cycles/orbits.parquet",
    output:
        f"{RESULTS}/cycles/cycle_B.csv",
    log:
        f"{RESULTS}/logs/cycle_B.log",
    params:
        config=view("analysis.solver", "model"),
        parameters=PARAMETERS,
        # point B of the paper's scenario (the published gamma of the cycle claim)
        gamma=lambda wc: next(c for c in _MANIFEST["claims"] if c["id"] == "cycle_B_stable")["check"]["args"]["gamma"],
    script:
        "../scripts/cycle_B.py"


rule fig_cycle_B:
    input:
        f"{RESULTS}/cycles/cycle_B.csv",
    output:
        figure("cycle_B"),
    log:
        f"{RESULTS}/logs/fig_cycle_B.log",
    script:
        "../scripts/fig_cycle_B.py"


REPORT_INPUTS.append(f"{FIG}/cycle_B.pdf")
