"""Attribution: each change of the consistent mapping alone, and each reading, on both variants; the changes that
remove the window over the governor box; the section."""

import pandas as pd

from hpu.analysis import attribution as att
from hpu.io import write_csv
from hpu.report.sections.attribution import write_section
from hpu.workflow import script_config

config, out = script_config(snakemake), snakemake.output  # (injected by Snakemake)
s = att.Attribution.from_config(config["analysis"]["attribution"], config["analysis"]["stability"]["hopf"])
case_params = [(c, att.case_parameters(config, c["changes"], c["reading"])) for c in att.cases(s)]
xtol, tol = config["analysis"]["stability"]["hopf"]["xtol"], config["analysis"]["stability"]["residual_tol"]
df = pd.DataFrame(att.attribution_table(case_params, s, xtol, tol))
write_csv(df, out.attribution)
write_csv(pd.DataFrame(att.governor_box(config, att.removing_changes(df), s, xtol, tol)), out.box)  # (T_c, sigma)
write_section(config, out, out)  # the section reads the tables just written
