# Small grids for the end-to-end test (merged over config.yaml with --configfile).
analysis:
  balance:
    statics_gammas: [1.0, 0.9, 0.8, 0.1]
    gamma_grid: {start: 0.1, stop: 1.5, num: 15}
    mg_form: currents
  audit:
    manifest: paper/published.yaml
    require_all: false
