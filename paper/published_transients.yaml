# Published values of the section "Analysis of transient processes" tested by
# tests/test_transients.py and tests/test_cycles.py, until the project's manifest
# paper/published.yaml (owned by the report developer) exists; then merge these entries there.
# Each entry: value, tolerance (absolute, for numbers), location in the paper's source.
amplitude_peak_gamma:
  value: 0.89
  tolerance: 0.005
  location: 'Sec. "Analysis of transient processes", text before Fig. amplituda: "the maximum value of the oscillation amplitude is reached at U = 0.89 U_nom"'
  note: "Tolerance half a step of the paper's two-decimal gamma values."
scenario_outcome:
  value: {A: stable, B: cycle, C: stable}
  location: 'Sec. "Analysis of transient processes", items 1-3 and Figs. U2, U3 (A: stable equilibrium), 0.9U2, 0.9U3 (B, U = 0.89 U_nom: stable limit cycle), 0.8U2, 0.8U3 (C, U = 0.7 U_nom: stable equilibrium)'
  note: "A must settle on the operating equilibrium (theta = theta_0) per the text: 'attracted to the equilibrium state, which corresponds to operating mode'."
transient_instability_interval:
  value: [0.85, 0.91]
  tolerance: 0.005
  location: 'Sec. "Analysis of transient processes", first paragraph: "unstable for gamma in [gamma_1 ~ 0.85; gamma_2 ~ 0.91]" (1000 s transients from a small neighbourhood)'
hidden_oscillations_found:
  value: false
  location: 'Sec. "Analysis of transient processes", footnote on hidden oscillations: "hidden oscillations are not found numerically and all simulated trajectories attract to the equilibrium states" (for gamma of local stability)'
