# Small grids for the end-to-end test (merged over config.yaml with --configfile).
analysis:
  balance:
    statics_gammas: [1.0, 0.9, 0.8, 0.1]
    gamma_grid: {start: 0.1, stop: 1.5, num: 15}
    mg_form: currents
  auto07p:
    in_report: false
    readings:
      default: {}
    gamma_min: 0.8
    gamma_max: 1.0
    n_gammas: 5
    n_shooting: 2
    ntst: 60
    ncol: 4
    eps: 1.0e-10
    epss: 1.0e-8
    ds_equilibria: 0.01
    ds_cycles: 0.05
    dsmax_cycles: 5.0
    nmx_cycles: 3000
