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
  stability:
    gamma_grid: {start: 0.1, stop: 1.5, num: 15}
    residual_tol: 1.0e-10
    linearization:
      gammas: [0.8, 0.88]
      control_eps: 1.0e-6
      jacobian_gamma: 0.88
      routh_grid: {start: 0.85, stop: 0.9, num: 6}
      candidates_grid: {start: 0.8, stop: 1.0, num: 5}
    hopf:
      gamma_grid: {start: 0.84, stop: 0.92, num: 9}
      xtol: 1.0e-6
      h_transversal: 1.0e-5
      h_forms: 1.0e-4
    readings_map:
      gamma_grid: {start: 0.84, stop: 0.92, num: 9}
      flux: [closed_form]
      deadband: [neglected]
      inertia: [J]
      T_c: [8.0]
      sigma: [1.0]
      points: [refined, printed_all]
      chunks: 2
    calibration:
      T_c_grid: [7.0, 8.0, 9.0]
