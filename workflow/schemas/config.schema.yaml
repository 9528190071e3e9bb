# JSON schema of config.yaml (Draft 2020-12, as Snakemake uses), used by snakemake.utils.validate in
# workflow/rules/common.smk and by hpu.config.validate_config (CLI, tests).
# Every key is listed; unknown keys are errors.
$schema: "https://json-schema.org/draft/2020-12/schema"
description: hpu configuration
type: object
additionalProperties: false
required: [parameters, model, analysis]

$defs:
  entry_common: &entry_common
    unit: {type: string}
    source: {type: string, minLength: 1}
    note: {type: string}
  number:
    type: object
    additionalProperties: false
    required: [value, unit, source]
    properties:
      value: {type: number}
      <<: *entry_common
  positive:
    type: object
    additionalProperties: false
    required: [value, unit, source]
    properties:
      value: {type: number, exclusiveMinimum: 0}
      <<: *entry_common
  nonnegative:
    type: object
    additionalProperties: false
    required: [value, unit, source]
    properties:
      value: {type: number, minimum: 0}
      <<: *entry_common
  unit_interval:
    type: object
    additionalProperties: false
    required: [value, unit, source]
    properties:
      value: {type: number, exclusiveMinimum: 0, maximum: 1}
      <<: *entry_common
  gamma:
    type: number
    exclusiveMinimum: 0
    maximum: 2
  gamma_grid:
    description: "an evenly spaced grid of gamma = U/U_nom, within (0, 2]"
    type: object
    additionalProperties: false
    required: [start, stop, num]
    properties:
      start: {$ref: '#/$defs/gamma'}
      stop: {$ref: '#/$defs/gamma'}
      num: {type: integer, minimum: 1}
  gamma_list:
    type: array
    minItems: 1
    items: {$ref: '#/$defs/gamma'}
  tolerance:
    type: number
    exclusiveMinimum: 0
    exclusiveMaximum: 1
  positive_number:
    type: number
    exclusiveMinimum: 0

properties:
  parameters:
    type: object
    additionalProperties: false
    required: [generator, derived, turbine, governor, base]
    properties:
      generator:
        type: object
        additionalProperties: false
        required: [n_0, f, p, r, x_s, x_d, x_q, x_d_p, x_d_pp, x_q_pp, T_r, T_d_pp, T_q_pp, J, E_r, U_nom, cos_theta_0]
        properties:
          n_0: {$ref: '#/$defs/positive'}
          f: {$ref: '#/$defs/positive'}
          p: {$ref: '#/$defs/positive'}
          r: {$ref: '#/$defs/nonnegative'}
          x_s: {$ref: '#/$defs/positive'}
          x_d: {$ref: '#/$defs/positive'}
          x_q: {$ref: '#/$defs/positive'}
          x_d_p: {$ref: '#/$defs/positive'}
          x_d_pp: {$ref: '#/$defs/positive'}
          x_q_pp: {$ref: '#/$defs/positive'}
          T_r: {$ref: '#/$defs/positive'}
          T_d_pp: {$ref: '#/$defs/positive'}
          T_q_pp: {$ref: '#/$defs/positive'}
          J: {$ref: '#/$defs/positive'}
          E_r: {$ref: '#/$defs/positive'}
          U_nom: {$ref: '#/$defs/positive'}
          cos_theta_0: {$ref: '#/$defs/unit_interval'}
      derived:
        type: object
        additionalProperties: false
        required: [x_ad, x_aq, x_r, x_sr, x_rd, x_rq, r_rd, r_rq, T_rd, T_rq]
        properties:
          x_ad: {$ref: '#/$defs/positive'}
          x_aq: {$ref: '#/$defs/positive'}
          x_r: {$ref: '#/$defs/positive'}
          x_sr: {$ref: '#/$defs/positive'}
          x_rd: {$ref: '#/$defs/positive'}
          x_rq: {$ref: '#/$defs/positive'}
          r_rd: {$ref: '#/$defs/positive'}
          r_rq: {$ref: '#/$defs/positive'}
          T_rd: {$ref: '#/$defs/positive'}
          T_rq: {$ref: '#/$defs/positive'}
      turbine:
        type: object
        additionalProperties: false
        required: [l_list, l_table, D, Q_nom, C, rho, p_u, p_l, k]
        properties:
          l_list: {$ref: '#/$defs/positive'}
          l_table: {$ref: '#/$defs/positive'}
          D: {$ref: '#/$defs/positive'}
          Q_nom: {$ref: '#/$defs/positive'}
          C: {$ref: '#/$defs/positive'}
          rho: {$ref: '#/$defs/positive'}
          p_u: {$ref: '#/$defs/positive'}
          p_l: {$ref: '#/$defs/nonnegative'}
          k: {$ref: '#/$defs/positive'}
      governor:
        type: object
        additionalProperties: false
        required: [z, sigma, T_c, rho_o, rho_c, mu_min, mu_max]
        properties:
          z: {$ref: '#/$defs/nonnegative'}
          sigma: {$ref: '#/$defs/positive'}
          T_c: {$ref: '#/$defs/positive'}
          rho_o: {$ref: '#/$defs/number'}
          rho_c: {$ref: '#/$defs/number'}
          mu_min: {$ref: '#/$defs/nonnegative'}
          mu_max: {$ref: '#/$defs/positive'}
      base:
        type: object
        additionalProperties: false
        required: [S_b, P_rated]
        properties:
          S_b: {$ref: '#/$defs/positive'}
          P_rated: {$ref: '#/$defs/positive'}
  model:
    type: object
    additionalProperties: false
    required: [reading]
    properties:
      variant: {enum: [faithful, consistent]}
      reading:
        type: object
        additionalProperties: false
        required: [flux, deadband, inertia, derived, omega_0, penstock_length, governor_form]
        properties:
          flux: {enum: [printed, closed_form]}
          deadband: {enum: [respected, neglected]}
          inertia: {enum: [J, J_omega_0, base_power]}
          derived: {enum: [published, recomputed]}
          omega_0: {enum: [rpm, rad_per_s]}
          penstock_length: {enum: [list, table]}
          governor_form: {enum: [derivation, printed]}
  analysis:
    type: object
    additionalProperties: false
    required: [balance]
    properties:
      balance:
        type: object
        additionalProperties: false
        required: [statics_gammas, gamma_grid, mg_form]
        properties:
          statics_gammas: {$ref: '#/$defs/gamma_list'}
          gamma_grid: {$ref: '#/$defs/gamma_grid'}
          mg_form: {enum: [currents, printed]}
      auto07p:
        type: object
        additionalProperties: false
        required: [in_report, readings, gamma_min, gamma_max, n_gammas, n_shooting, ntst, ncol, eps, epss,
                   ds_equilibria, ds_cycles, dsmax_cycles, nmx_cycles]
        properties:
          in_report: {type: boolean}
          readings:
            type: object
            minProperties: 1
            propertyNames: {pattern: "^[A-Za-z][A-Za-z0-9_]*$"}
            additionalProperties:
              type: object
              propertyNames: {pattern: "^(model|parameters)\\."}
              additionalProperties: {type: [string, number, boolean]}
          gamma_min: {$ref: '#/$defs/gamma'}
          gamma_max: {$ref: '#/$defs/gamma'}
          n_gammas: {type: integer, minimum: 1, maximum: 1000}
          n_shooting: {type: integer, minimum: 1, maximum: 1000}
          ntst: {type: integer, minimum: 2, maximum: 2000}
          ncol: {type: integer, minimum: 2, maximum: 7}
          eps: {type: number, exclusiveMinimum: 0, maximum: 1.0e-4}
          epss: {type: number, exclusiveMinimum: 0, maximum: 1.0e-2}
          ds_equilibria: {type: number, exclusiveMinimum: 0, maximum: 1}
          ds_cycles: {type: number, exclusiveMinimum: 0}
          dsmax_cycles: {type: number, exclusiveMinimum: 0}
          nmx_cycles: {type: integer, minimum: 1, maximum: 100000}
