# The default reading's Hopf interval at the ends of the plausible ranges of the
# unpublished or contradictory values (analysis.uncertainty), each alone, and at each printed input
# of the manifest -+ half a unit of its last printed digit (digits.csv; ~30 s in all); the governor values
# together are the attribution's governor box (results/attribution/governor_box.csv). Tables and macros in the codim-2 section (rule codim2_report).

from hpu.analysis.uncertainty import digit_cases, end_cases
from hpu.report.manifest import load_manifest, printed_inputs

UNC = f"{RESULTS}/uncertainty"
UNC_MANIFEST = config["analysis"]["audit"]["manifest"]


rule uncertainty:
    input:
        manifest=UNC_MANIFEST,  # the printed inputs and their tolerances
    output:
        ends=f"{UNC}/ends.csv",
        digits=f"{UNC}/digits.csv",
    log:
        f"{RESULTS}/logs/uncertainty.log",
    params:
        config=view("analysis.uncertainty", "analysis.codim2.uncertainty", "analysis.stability.residual_tol", "model"),
        # the Parameters of every range end and of every printed input's ends
        parameters=built_cases(end_cases(config) | digit_cases(printed_inputs(load_manifest(UNC_MANIFEST)))),
    script:
        "../scripts/uncertainty.py"
