$schema: "https://json-schema.org/draft/2020-12/schema"
title: wahwah device file (config/devices/*.yaml)
type: object
additionalProperties: false
required: [name, transmons, bias_points, drives]
$defs:
  positive: {type: number, exclusiveMinimum: 0}
  transmon:
    type: object
    additionalProperties: false
    properties:
      f01_GHz: {$ref: "#/$defs/positive"}
      anharmonicity_MHz: {type: number, exclusiveMaximum: 0}
      coherence:
        type: object
        additionalProperties: false
        required: [T1_us, T1_21_us, T2_ramsey_us, T2_echo_us]
        properties:
          T1_us: {$ref: "#/$defs/positive"}
          T1_21_us: {$ref: "#/$defs/positive"}
          T2_ramsey_us: {$ref: "#/$defs/positive"}
          T2_echo_us: {$ref: "#/$defs/positive"}
      rabi_ratio:
        type: object
        additionalProperties: false
        required: ["01", "12"]
        properties:
          "01": {$ref: "#/$defs/positive"}
          "12": {$ref: "#/$defs/positive"}
      readout:
        type: object
        additionalProperties: false
        properties:
          f_resonator_GHz: {$ref: "#/$defs/positive"}
          kappa_MHz: {$ref: "#/$defs/positive"}
          chi_MHz: {type: number}
          single_shot_fidelity: {type: number, exclusiveMinimum: 0, maximum: 1}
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
  name: {type: string}
  description: {type: string}
  transmons:
    type: object
    description: two or more transmons on one feedline, by name (a letter, then letters, digits, _)
    minProperties: 2
    propertyNames: {$ref: "#/$defs/name"}
    additionalProperties: {$ref: "#/$defs/transmon"}
  bias_points:
    type: object
    minProperties: 1
    patternProperties:
      "^[0-9]+$":
        type: object
        additionalProperties: {$ref: "#/$defs/transmon"}
    additionalProperties: false
  drives:
    type: object
    description: one drive per transmon, named after it (its carrier is that transmon's f01)
    additionalProperties: {$ref: "#/$defs/drive"}
