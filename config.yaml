# hpu configuration: the single source of truth for every quantity the model uses.
#
# Each parameter entry has: value, unit, source, and an optional note.
# `source` cites the paper (../shared/seed/000_b13cb6c54317f30a.txt) by table or
# section, or says "assumption: ..." when the paper leaves the value open.
# Where the paper contradicts itself, both values are kept and `model.reading`
# selects the one used.

parameters:
  generator:            # Table 1 (SVF-1285/275-42 UHL4) and Sec. "Mathematical model of synchronous generator"
    n_0:   {value: 142.8, unit: rpm, source: "Table 1 (printed as '142.8 [rad/s]')", note: "Used in the parameter list as omega_0 = 2*pi*142.8/60 rad/s, i.e. the printed unit is a typo for rpm; see model.reading.omega_0."}
    f:     {value: 50.0, unit: Hz, source: "Sec. 3, text: f = 50 Hz"}
    p:     {value: 21, unit: "1", source: "Sec. 3, text: 21 pole pairs", note: "2*pi*f/p = 14.96 rad/s, i.e. 142.86 rpm, consistent with n_0."}
    r:     {value: 0.0034, unit: p.u., source: "Table 1"}
    x_s:   {value: 0.184, unit: p.u., source: "Table 1"}
    x_d:   {value: 1.58, unit: p.u., source: "Table 1"}
    x_q:   {value: 0.97, unit: p.u., source: "Table 1"}
    x_d_p: {value: 0.43, unit: p.u., source: "Table 1 (x_d', printed 'transient resistance')"}
    x_d_pp: {value: 0.30, unit: p.u., source: "Table 1 (x_d'')"}
    x_q_pp: {value: 0.31, unit: p.u., source: "Table 1 (x_q'')"}
    T_r:   {value: 8.21, unit: s, source: "Table 1"}
    T_d_pp: {value: 0.143, unit: s, source: "Table 1 (T_d'')"}
    T_q_pp: {value: 0.243, unit: s, source: "assumption: renatyv/hydropower-model GenModel.m (the authors' group, later public MATLAB model)", note: "Not printed in the paper, but r_rq needs it."}
    J:     {value: 25.5e+6, unit: kg m^2, source: "Table 1"}
    E_r:   {value: 530.0, unit: "p.u. (printed also as V)", source: "Table 1 ('530 [V]') and parameter list ('530 [p.u.]')", note: "Used as a plain number beside U in volts."}
    U_nom: {value: 15750.0, unit: V, source: "Table 1 (15.75 kV); used in volts in Figs. U2-0.8U3"}
    cos_theta_0: {value: 0.9, unit: "1", source: "Sec. 3: theta_0 = arccos(0.9)"}
  derived:              # printed values of the parameter list, Sec. "Calculation of generator and turbine parameters"
    x_ad:  {value: 1.396, unit: p.u., source: "parameter list: x_ad = x_d - x_s"}
    x_aq:  {value: 0.786, unit: p.u., source: "parameter list: x_aq = x_q - x_s"}
    x_r:   {value: 1.6946, unit: p.u., source: "parameter list: x_r = x_ad^2/(x_d - x_d')"}
    x_sr:  {value: 0.2986, unit: p.u., source: "parameter list: x_sr = x_r - x_ad"}
    x_rd:  {value: 1.6155, unit: p.u., source: "parameter list: x_rd = x_ad + (1/(x_d''-x_s) - 1/x_ad - 1/x_sr)^-1"}
    x_rq:  {value: 0.9361, unit: p.u., source: "parameter list: x_rq = x_aq + (1/(x_q''-x_s) - 1/x_aq)^-1"}
    r_rd:  {value: 0.1246, unit: p.u., source: "parameter list: r_rd = (x_rd x_d - x_ad^2) x_rd / (omega_0 x_d x_d' T_d'')"}
    r_rq:  {value: 0.0823, unit: p.u., source: "parameter list: r_rq = (x_rq x_q - x_aq^2) / (omega_0 x_q T_q'')"}
    T_rd:  {value: 0.8666, unit: s, source: "parameter list: T_rd = x_rd/(omega_0 r_rd)"}
    T_rq:  {value: 0.7604, unit: s, source: "parameter list: T_rq = x_rq/(omega_0 r_rq)"}
  turbine:              # Table 2 (RO-230/833-B-677) and the parameter list
    l_list:   {value: 192.0, unit: m, source: "parameter list: l = 192 m", note: "Table 2 prints 212 m; see model.reading.penstock_length."}
    l_table:  {value: 212.0, unit: m, source: "Table 2: length of penstock 212 m", note: "212 m is also the head before the accident (Introduction)."}
    D:     {value: 7.5, unit: m, source: "Table 2; S = pi/4 D^2 in the parameter list"}
    Q_nom: {value: 358.0, unit: m^3/s, source: "Table 2 (Q_nom) and parameter list (Q_max)"}
    C:     {value: 0.27, unit: m^3 m^0.5 kg^-0.5, source: "parameter list"}
    rho:   {value: 980.0, unit: kg/m^3, source: "parameter list: 0.98e3"}
    p_u:   {value: 2.7e+6, unit: Pa, source: "parameter list"}
    p_l:   {value: 0.35e+6, unit: Pa, source: "parameter list"}
    k:     {value: 40.0, unit: kg m^2/s^2, source: "parameter list; Fig. mu_0U caption (k = 40)"}
  governor:             # Sec. "Mathematical model of speed governor"
    z:       {value: 0.002, unit: p.u., source: "Sec. governor: z = 0.002", note: "The text says this is 30 mHz; 0.002 of 50 Hz is 100 mHz, 30 mHz would be z = 0.0006."}
    sigma:   {value: 1.0, unit: "1", source: "assumption: the paper's Jacobian has j_92 = 1/T_c, i.e. |sigma| = 1", note: "Not printed; calibrated together with T_c (see the readings map)."}
    T_c:     {value: 8.0, unit: s, source: "assumption: calibrated to the published instability interval [0.86, 0.90]", note: "Not printed. See results/stability/readings_map.csv."}
    rho_o:   {value: -0.1, unit: "1", source: "assumption: lower limit of chi_rho, wide enough not to act near the operating point", note: "The paper says the parameters are chosen so that the governor does not saturate."}
    rho_c:   {value: 0.1, unit: "1", source: "assumption: upper limit of chi_rho, symmetric to rho_o"}
    mu_min:  {value: 0.0, unit: p.u., source: "assumption: fully closed guide vanes"}
    mu_max:  {value: 0.865, unit: p.u., source: "assumption: mu at which Q_st = C mu sqrt(p_u - p_l) reaches Q_max = 358 m^3/s"}
  base:                 # per-unit bases the paper leaves open
    S_b:     {value: 711.111e+6, unit: VA, source: "assumption: rated apparent power 640 MW / 0.9 (renatyv/hydropower-model GenModel.m)", note: "The paper defines T_J = J omega_0^2 / S_b but never gives S_b."}
    P_rated: {value: 640.0e+6, unit: W, source: "assumption: renatyv/hydropower-model GenModel.m, rated active power"}

model:
  variant: faithful           # faithful | consistent: the paper's model (with the readings below) or the dimensionally consistent per-unit model (issue 7)
  reading:
    flux: closed_form          # printed | closed_form: psi_rd, psi_rq equations as printed, or as implied by the paper's closed-form inverses (X_d ... P_rq)
    deadband: neglected        # respected | neglected: chi_s with the deadband z, or chi_s(s) = s as in the paper's Jacobian (j_92 = 1/T_c)
    inertia: J                 # J | J_omega_0 | base_power: T_J numerically equal to J, T_J = J omega_0, or T_J = J omega_0^2 / S_b
    derived: published         # published | recomputed: the derived generator parameters as printed or recomputed from Table 1
    omega_0: rpm               # rpm | rad_per_s: omega_0 = 2 pi n_0 / 60 (as used) or omega_0 = n_0 (Table 1 label)
    penstock_length: list      # list | table: l = 192 m (parameter list) or 212 m (Table 2)
    governor_form: derivation  # derivation | printed: mu' = (rho - xi_rho)/T_c, or xi_rho inside chi_rho as in the final printed equation

analysis:
  balance:                     # Sec. "Operating modes": Figs. pic_statics, mu_0U, pic_static, PU
    statics_gammas: [1.0, 0.9, 0.8, 0.1]   # the four lines of Fig. pic_statics
    gamma_grid: {start: 0.02, stop: 1.6, num: 159}
    mg_form: currents          # currents | printed: M_G from the steady-state currents, or the paper's closed form
  auto07p:                     # issue 8: cross-check against AUTO-07p; optional target `snakemake auto07p` (needs apt packages auto-07p, gfortran)
    in_report: false           # true: the report depends on the cross-check (and so needs AUTO-07p); false: its section says it was not run
    readings:                  # name -> dotted config overrides of each reading cross-checked (the ones with an unstable interval)
      default: {}
      penstock_table: {model.reading.penstock_length: table}
      derived_recomputed: {model.reading.derived: recomputed}
    gamma_min: 0.8             # window of the continuation in gamma (from gamma = 1 downwards)
    gamma_max: 1.0
    n_gammas: 41               # AUTO user points (UZR) evenly spaced strictly between the two Hopf points
    n_shooting: 7              # hpu's reference shooting at this many of them
    ntst: 80                   # AUTO mesh intervals (NTST) and collocation points (NCOL)
    ncol: 4
    eps: 1.0e-10               # AUTO EPSL = EPSU (Newton tolerances, relative)
    epss: 1.0e-8               # AUTO EPSS (location of special points)
    ds_equilibria: 0.01        # |DS| = DSMAX of the equilibrium run (gamma steps, y = 0 on that branch)
    ds_cycles: 0.05            # first step and DSMAX of the cycle run (AUTO's scaled variables)
    dsmax_cycles: 5.0
    nmx_cycles: 3000           # step limit of the cycle run
