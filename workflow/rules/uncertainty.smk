# The default reading's Hopf interval at the ends of the plausible ranges of the
# unpublished or contradictory values (analysis.uncertainty), each alone (~10 s); the governor values
# together are the attribution's governor box (results/attribution/governor_box.csv). Table and macros in the codim-2 section (rule codim2_report).

from hpu.analysis.uncertainty import end_cases

UNC = f"{RESULTS}/uncertainty"


rule uncertainty:
    output:
        ends=f"{UNC}/ends.csv",
    log:
        f"{RESULTS}/logs/uncertainty.log",
    params:
        config=view("analysis.uncertainty", "analysis.codim2.uncertainty", "analysis.stability.residual_tol", "model"),
        # the Parameters of every range end
        parameters=built_cases(end_cases(config)),
    script:
        "../scripts/uncertainty.py"
