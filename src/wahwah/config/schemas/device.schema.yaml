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
