# Small grids for the end-to-end test (merged over config.yaml with --configfile).
analysis:
  balance:
    statics_gammas: [1.0, 0.9, 0.8, 0.1]
    gamma_grid: {start: 0.1, stop: 1.5, num: 15}
    mg_form: currents
  consistent:
    gamma_grid: {start: 0.1, stop: 1.5, num: 57}
    spectrum_gammas: [0.4, 1.0]
    mg_form: currents
    em_band_Hz: [0.5, 2.0]
    governor_scan:
      sigma: [3.333, 25.0]
      T_c: [0.5, 8.0]
      gamma_grid: {start: 0.1, stop: 1.5, num: 15}
  audit:
    manifest: paper/published.yaml
    require_all: false
