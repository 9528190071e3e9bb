# Published stability numbers tested by the stability stage (to be merged into
# paper/published.yaml, the report developer's manifest). Locations refer to the
# paper's LaTeX source (../shared/seed/000_b13cb6c54317f30a.txt).
# Tolerances: the paper prints these as "gamma ~ 0.86" etc. with two decimals, i.e.
# +-0.005 from rounding; we allow 0.01 (one unit in the last printed digit) because
# the instability interval also depends on the unpublished T_c/sigma.
instability_interval_lsqnonlin:
  value: [0.86, 0.90]
  tolerance: 0.01
  location: "Sec. Local analysis, text after the footnote: unstable for gamma in [gamma_1 ~ 0.86; gamma_2 ~ 0.9] (Fig. eq_lsqnonlin)"
instability_interval_routh_raw:
  value: [0.84, 1.17]
  tolerance: 0.01
  location: "Sec. Local analysis, footnote: Routh-Hurwitz for the Jacobian matrix, unstable for gamma in [0.84; 1.17]"
all_unstable_eig:
  value: "all equilibria unstable for all gamma"
  location: "Sec. Local analysis, footnote: eig from MATLAB"
other_equilibria_unstable:
  value: "the rest three equilibria are always unstable"
  location: "Sec. Local analysis, text under Fig. eq_lsqnonlin"
equilibrium_count:
  value: [0, 4]
  location: "Sec. Local analysis: 0, 1, 2, 3 or 4 equilibrium points on [0, 2 pi)"
transient_instability_interval:
  value: [0.85, 0.91]
  tolerance: 0.01
  location: "Sec. Analysis of transient processes (not tested here: transient stage)"
mu_0_not_saturated:
  value: "mu_0(U) does not fall on the saturation for the allowed U"
  location: "Sec. Operating modes"
