$schema: "https://json-schema.org/draft/2020-12/schema"
title: wahwah run configuration (config/config.yaml)
type: object
additionalProperties: false
required: [device, bias_points, gate_times_ns, pulses, calibration, numerics, stroboscopic]
$defs:
  positive: {type: number, exclusiveMinimum: 0}
  theta: {type: string, enum: [pi, pi/2]}
properties:
  device: {type: string, description: path of the device YAML file}
  device_overrides: {type: object, default: {}, description: deep-merged onto the device file}
  bias_points:
    type: array
    minItems: 1
    items: {type: integer}
  gate_times_ns:
    type: array
    minItems: 1
    items: {$ref: "#/$defs/positive"}
  pulses:
    type: object
    additionalProperties: false
    required: [table]
    properties:
      sigma_over_tg: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.25}
      edge_offset: {type: boolean, default: false}
      sample_rate_GSps: {$ref: "#/$defs/positive", default: 1.0}
      table:
        type: array
        items:
          type: object
          additionalProperties: false
          required: [bias_point, tg_ns, target, envelope, theta, beta_ns]
          properties:
            bias_point: {type: integer}
            tg_ns: {$ref: "#/$defs/positive"}
            target: {type: string, enum: [qa, qb]}
            envelope: {type: string, enum: [drag, wahwah]}
            theta: {$ref: "#/$defs/theta"}
            Am: {type: number, minimum: -1, maximum: 1, default: 0.0}
            fm_MHz: {type: number, minimum: 0, default: 0.0}
            beta_ns: {type: number}
  calibration:
    type: object
    additionalProperties: false
    properties:
      xtol: {type: number, exclusiveMinimum: 0, maximum: 0.01, default: 1.0e-6}
  numerics:
    type: object
    additionalProperties: false
    properties:
      levels: {type: integer, minimum: 3, maximum: 8, default: 4}
      dt_ns: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.2}
  stroboscopic:
    type: object
    additionalProperties: false
    properties:
      bias_point: {type: integer, default: 1}
      tg_ns: {$ref: "#/$defs/positive", default: 16}
      buffer_ns: {type: number, minimum: 0, default: 2.0}
      n_pulses: {type: integer, minimum: 1, default: 4}
      phase_step_deg:
        type: object
        additionalProperties: false
        properties:
          pi: {type: number, default: 237.0}
          pi/2: {type: number, default: 319.0}
      pulse_parameters: {type: string, enum: [paper, calibrated], default: paper}
  decoherence:
    type: object
    additionalProperties: false
    default: {}
    properties:
      bias_point: {type: integer, default: 1}
      tg_ns: {$ref: "#/$defs/positive", default: 16}
      pulse_parameters: {type: string, enum: [paper, calibrated], default: paper}
      superop_dt_ns: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.2}
      t_max_us: {$ref: "#/$defs/positive", default: 4.0}
      quadrature_tol: {type: number, exclusiveMinimum: 0, maximum: 0.1, default: 1.0e-4}
      cache_dir: {type: string, default: results/superops/cache}
      correlation_time_us:
        type: object
        additionalProperties: false
        default: {}
        properties:
          qa: {oneOf: [{type: "null"}, {$ref: "#/$defs/positive"}], default: null}
          qb: {oneOf: [{type: "null"}, {$ref: "#/$defs/positive"}], default: null}
      telegraph_states: {type: integer, minimum: 3, maximum: 80, default: 25}
      coherence:
        type: object
        additionalProperties: false
        default: {}
        properties:
          pulse_parameters: {type: string, enum: [paper, calibrated], default: calibrated}
          points: {type: integer, minimum: 11, default: 81}
          ramsey_span: {$ref: "#/$defs/positive", default: 3.0}
          echo_span: {$ref: "#/$defs/positive", default: 3.0}
          fringes: {$ref: "#/$defs/positive", default: 6}
      virtual_z:
        type: object
        additionalProperties: false
        default: {}
        properties:
          n_max: {type: integer, minimum: 2, default: 8}
          buffer_ns: {type: number, minimum: 0, default: 2.0}
          axes:
            type: array
            minItems: 1
            items: {type: string, enum: [x, y]}
            default: [x, y]
          qb_drive_coupling_to_qa:
            oneOf:
              - {type: string, enum: [derived, fitted]}
              - {type: number, exclusiveMinimum: 0}
            default: derived
          coupling_scan:
            type: object
            additionalProperties: false
            default: {}
            properties:
              min: {$ref: "#/$defs/positive", default: 0.25}
              max: {$ref: "#/$defs/positive", default: 2.5}
              points: {type: integer, minimum: 2, default: 10}
          optima_table: {type: [string, "null"], default: null}
      idling:
        type: object
        additionalProperties: false
        default: {}
        properties:
          transmon: {type: string, enum: [qa, qb], default: qb}
          t_max_us: {$ref: "#/$defs/positive", default: 4.0}
          points: {type: integer, minimum: 2, default: 81}
  landscape:
    type: object
    additionalProperties: false
    default: {}
    properties:
      Am_min: {type: number, minimum: -1, maximum: 0, default: -1.0}
      Am_max: {type: number, minimum: 0, maximum: 1, default: 1.0}
      n_Am: {type: integer, minimum: 3, default: 41}
      fm_min_MHz: {type: number, minimum: 0, default: 0.0}
      fm_max_MHz: {type: number, exclusiveMinimum: 0, default: 100.0}
      n_fm: {type: integer, minimum: 2, default: 41}
      n_phases: {type: integer, minimum: 1, default: 200}
      n_pulses: {type: integer, minimum: 1, default: 4}
      buffer_ns: {type: number, minimum: 0, default: 2.0}
      beta_start_ns: {type: number, default: 0.5}
      max_gate_error: {type: number, exclusiveMinimum: 0, maximum: 1, default: 1.0e-2}
      calibration_tol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3, default: 1.0e-7}
      max_iterations: {type: integer, minimum: 1, default: 40}
      optimiser_starts: {type: integer, minimum: 1, default: 3}
      optimiser_max_evals: {type: integer, minimum: 10, default: 200}
