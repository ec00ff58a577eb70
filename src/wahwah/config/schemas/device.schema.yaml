$schema: "https://json-schema.org/draft/2020-12/schema"
title: wahwah device file (config/devices/*.yaml)
type: object
additionalProperties: false
required: [name, transmons, bias_points, drives]
$defs:
  positive: {type: number, exclusiveMinimum: 0}
  transmon:
    type: object
    description: "one transmon (under bias_points.<n>: its values at that bias point, merged onto transmons.<name>)"
    additionalProperties: false
    properties:
      f01_GHz: {$ref: "#/$defs/positive", description: "0-1 transition frequency"}
      anharmonicity_MHz: {type: number, exclusiveMaximum: 0, description: "f12 - f01 (negative)"}
      coherence:
        description: "Table S2: T1 (1->0), T1 (2->1), T2 Ramsey and echo"
        type: object
        additionalProperties: false
        required: [T1_us, T1_21_us, T2_ramsey_us, T2_echo_us]
        properties:
          T1_us: {$ref: "#/$defs/positive", description: "Table S2; T2 <= 2 T1 is enforced"}
          T1_21_us: {$ref: "#/$defs/positive", description: "Table S2; T2 <= 2 T1 is enforced"}
          T2_ramsey_us: {$ref: "#/$defs/positive", description: "Table S2; T2 <= 2 T1 is enforced"}
          T2_echo_us: {$ref: "#/$defs/positive", description: "Table S2; T2 <= 2 T1 is enforced"}
      rabi_ratio:
        description: "Rabi frequency of equal-amplitude resonant drives, relative to Q_a 0-1"
        type: object
        additionalProperties: false
        required: ["01", "12"]
        properties:
          "01": {$ref: "#/$defs/positive", description: "Rabi frequency of equal-amplitude resonant drives, relative to Q_a 0-1"}
          "12": {$ref: "#/$defs/positive", description: "Rabi frequency of equal-amplitude resonant drives, relative to Q_a 0-1"}
      readout:
        description: "readout resonator and single-shot fidelity"
        type: object
        additionalProperties: false
        properties:
          f_resonator_GHz: {$ref: "#/$defs/positive", description: "readout resonator; kappa and chi as kappa/2pi, chi/2pi"}
          kappa_MHz: {$ref: "#/$defs/positive", description: "readout resonator; kappa and chi as kappa/2pi, chi/2pi"}
          chi_MHz: {type: number, description: "readout resonator; kappa and chi as kappa/2pi, chi/2pi"}
          single_shot_fidelity: {type: number, exclusiveMinimum: 0, maximum: 1, description: "readout resonator; kappa and chi as kappa/2pi, chi/2pi"}
  drive:
    type: object
    additionalProperties: false
    description: couplings[k] lists lambda of the 0-1, 1-2, ... transitions of transmon k
    properties:
      couplings:
        type: object
        description: one list per transmon of the device (checked in wahwah.config.devicefile)
        additionalProperties: {$ref: "#/$defs/couplings"}
  couplings:
    type: array
    minItems: 2
    description: lambda_1 (0-1) and lambda_2 (1-2) at least; the leakage transition must be reached
    items: {$ref: "#/$defs/positive"}
  name:
    type: string
    pattern: "^[A-Za-z][A-Za-z0-9_]*$"

properties:
  name: {type: string, description: "the device's name (printed, and in the sidecars)"}
  description: {type: string, description: "free text"}
  transmons:
    type: object
    description: two or more transmons on one feedline, by name (a letter, then letters, digits, _)
    minProperties: 2
    propertyNames: {$ref: "#/$defs/name"}
    additionalProperties: {$ref: "#/$defs/transmon"}
  bias_points:
    description: "Q_b bias points to simulate (keys of the device's `bias_points`)"
    type: object
    minProperties: 1
    patternProperties:
      "^[0-9]+$":
        type: object
        description: "one bias point (an integer): per transmon the values that differ there"
        additionalProperties: {$ref: "#/$defs/transmon"}
    additionalProperties: false
  drives:
    type: object
    description: one drive per transmon, named after it (its carrier is that transmon's f01)
    additionalProperties: {$ref: "#/$defs/drive"}
  extensions:
    type: object
    additionalProperties: false
    description: >-
      optional physics beyond the supplement's model (issue 20 §2, docs/modelling/model_comparison.md);
      absent or every switch at its default: the supplement's model, unchanged
    properties:
      bus_coupling_MHz:
        type: number
        default: 0
        description: >-
          J/2pi, the exchange coupling J (a_a^dag a_b + h.c.) of Q_a and Q_b through the bus resonator
          (5.16 GHz; either sign: the bus mode's voltage can differ in sign at the two transmons); 0:
          uncoupled (the supplement's model)
      line_bandwidth_MHz:
        description: >-
          3 dB bandwidth of the drive line's low-pass (the robustness stage's AWG model: sample, hold,
          filter); null: no line distortion (the supplement's model)
        default: null
        oneOf:
          - {type: "null"}
          - {type: number, exclusiveMinimum: 0}
      line_filter:
        enum: [first_order, gaussian]
        default: first_order
        description: the line's low-pass (wahwah.physics.awg.FILTERS); used with line_bandwidth_MHz
      line_sample_rate_GSps:
        $ref: "#/$defs/positive"
        default: 1.2
        description: clock of the AWG whose held samples the line filters (Tektronix AWG5014, 1.2 GS/s)
      coupling_slopes_per_GHz:
        type: object
        default: {}
        description: >-
          d lambda / d f of each drive's couplings (drive -> transmon -> [0-1, 1-2, ...] slopes, 1/GHz) at
          the carrier: lambda_l(f_c + f) = lambda_l + s_l f, applied to the pulse spectrum each transition
          sees; {}: frequency-independent couplings (the supplement's model)
        additionalProperties:
          type: object
          description: transmon -> slopes of its 0-1, 1-2, ... couplings to this drive (1/GHz)
          additionalProperties:
            type: array
            minItems: 1
            description: slope of lambda_1, lambda_2, ... (1/GHz); missing ones are 0
            items: {type: number}
