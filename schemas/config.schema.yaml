$schema: "https://json-schema.org/draft/2020-12/schema"
title: GESC cyclic-loading study configuration
description: >
  One schema for Snakemake's validate() at parse time and for gesc.config.load_config(),
  which every script uses. Section definitions carry types and ranges; the top level adds
  which keys are required. A scale override may set any subset of a section's keys.
  Cross-field checks that JSON Schema cannot express live in gesc/config.py.
type: object
additionalProperties: false
required: [scale, seeds, model, plate, load, packing, materials, calibration, columns, dem, theory, cases, scales]
properties:
  scale: {type: string, description: "name of an entry of `scales`"}
  seeds:
    type: array
    minItems: 1
    uniqueItems: true
    items: {type: integer, minimum: 0, maximum: 2147483647}
  model: {allOf: [{$ref: "#/$defs/model"}, {required: [width_mm, height_mm, cushion_thickness_mm, underlying_layer_thickness_mm, out_of_plane_thickness_mm, gravity_m_per_s2]}]}
  plate: {allOf: [{$ref: "#/$defs/plate"}, {required: [width_mm, thickness_mm, mass_kg]}]}
  load: {allOf: [{$ref: "#/$defs/load"}, {required: [waveform, peak_load_N, frequency_Hz, cycles]}]}
  packing: {allOf: [{$ref: "#/$defs/packing"}, {required: [particle_count, sand_radius_min_mm, sand_radius_max_mm, aggregate_radius_min_mm, aggregate_radius_max_mm, encasement_radius_mm, min_area_fraction, max_area_fraction]}]}
  materials: {allOf: [{$ref: "#/$defs/materials"}, {required: [sand, aggregate, encasement]}]}
  calibration: {allOf: [{$ref: "#/$defs/calibration"}, {required: [micro_parameters, confining_stresses_kPa, reference_confining_kPa, sample_particles, sample_aspect_ratio, inertial_number, max_axial_strain, tolerance, max_iterations, search_bounds]}]}
  columns: {allOf: [{$ref: "#/$defs/columns"}, {required: [count_under_plate, spacing_mm]}]}
  dem: {allOf: [{$ref: "#/$defs/dem"}, {required: [local_damping, timestep_safety, encasement_mass_scale, aggregate_mass_scale, steps_per_cycle, steps_per_cycle_source, steps_per_cycle_candidates, loading_protocol, step_calibration, settle_steps, settle_unbalanced_force, settle_max_factor, zero_load_drift_limit_mm, zero_load_drift_max_windows, stress_band_mm, checkpoint_every_cycles, threads, fine_record_cycles, vtk]},
       {properties: {step_calibration: {required: [cycles, accumulation_from_cycle]},
                     staged_loading: {required: [levels_per_half_cycle, ramp_steps, window_steps, rest_settlement_mm, rest_fraction, max_unbalanced_force, max_steps_per_level]}}}]}
  theory: {allOf: [{$ref: "#/$defs/theory"}, {required: [beta_R, xi_R, lambda, cyclic_ratio_m, numeric_segments, load_model, material_properties]}]}
  cases:
    type: object
    minProperties: 1
    propertyNames: {pattern: "^[A-Za-z][A-Za-z0-9_]*$"}
    additionalProperties: {$ref: "#/$defs/case"}
  scales:
    type: object
    minProperties: 1
    propertyNames: {pattern: "^[a-z][a-z0-9_]*$"}
    additionalProperties: {$ref: "#/$defs/scale_override"}

$defs:
  positive: {type: number, exclusiveMinimum: 0}
  model:
    type: object
    additionalProperties: false
    properties:
      width_mm: {type: number, exclusiveMinimum: 0, maximum: 10000}
      height_mm: {type: number, exclusiveMinimum: 0, maximum: 10000}
      cushion_thickness_mm: {type: number, minimum: 0, maximum: 10000}
      underlying_layer_thickness_mm: {type: number, minimum: 0, maximum: 10000}
      out_of_plane_thickness_mm: {type: number, exclusiveMinimum: 0, maximum: 10000}
      gravity_m_per_s2: {type: number, minimum: 0, maximum: 100}
  plate:
    type: object
    additionalProperties: false
    properties:
      width_mm: {type: number, exclusiveMinimum: 0}
      thickness_mm: {type: number, exclusiveMinimum: 0}
      mass_kg: {type: number, exclusiveMinimum: 0}
  load:
    type: object
    additionalProperties: false
    properties:
      waveform: {enum: [half_sine]}
      peak_load_N: {type: number, exclusiveMinimum: 0, maximum: 1.0e+6}
      frequency_Hz: {type: number, exclusiveMinimum: 0, maximum: 1000}
      cycles: {type: integer, minimum: 1, maximum: 100000}
  packing:
    type: object
    additionalProperties: false
    properties:
      particle_count: {type: integer, minimum: 100, maximum: 2000000}
      sand_radius_min_mm: {type: number, exclusiveMinimum: 0}
      sand_radius_max_mm: {type: number, exclusiveMinimum: 0}
      aggregate_radius_min_mm: {type: number, exclusiveMinimum: 0}
      aggregate_radius_max_mm: {type: number, exclusiveMinimum: 0}
      encasement_radius_mm: {type: number, exclusiveMinimum: 0}
      min_area_fraction: {type: number, exclusiveMinimum: 0, maximum: 0.9069}
      max_area_fraction: {type: number, exclusiveMinimum: 0, maximum: 0.9069}
  granular_material:
    type: object
    additionalProperties: false
    properties:
      youngs_modulus_MPa: {type: number, exclusiveMinimum: 0, maximum: 1.0e+6}
      poisson_ratio: {type: number, minimum: 0, exclusiveMaximum: 0.5}
      friction_angle_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90}
      density_kg_m3: {type: number, exclusiveMinimum: 0, maximum: 30000}
      contact_normal_stiffness_N_per_m: {type: number, exclusiveMinimum: 0}
      contact_stiffness_ratio: {type: number, exclusiveMinimum: 0, maximum: 10}
      contact_friction_deg: {type: number, minimum: 0, exclusiveMaximum: 90}
      rolling_friction: {type: number, minimum: 0, maximum: 2, description: "eta: largest rolling moment = eta min(R1, R2) Fn (0: discs roll freely)"}
      rolling_stiffness_factor: {type: number, minimum: 0, maximum: 100, description: "alpha: rolling stiffness kr = alpha ks R1 R2"}
      calibration_start:
        type: object
        additionalProperties: false
        description: "start of the biaxial calibration's search (default: the contact values above)"
        properties:
          kn_N_per_m: {type: number, exclusiveMinimum: 0}
          ks_ratio: {type: number, exclusiveMinimum: 0, maximum: 10}
          friction_deg: {type: number, minimum: 0, exclusiveMaximum: 90}
  encasement_material:
    type: object
    additionalProperties: false
    properties:
      printed_linear_modulus: {type: number}
      printed_stiffness_ratio: {type: number}
      printed_bond_modulus: {type: number}
      tensile_stiffness_kN_per_m: {type: number, exclusiveMinimum: 0, maximum: 1.0e+5}
      tensile_strength_kN_per_m: {type: number, exclusiveMinimum: 0, maximum: 1.0e+4}
      shear_strength_kN_per_m: {type: number, exclusiveMinimum: 0, maximum: 1.0e+4}
      bending_stiffness_factor: {type: number, minimum: 0, maximum: 100}
      rolling_friction: {type: number, minimum: 0, maximum: 2, description: "eta of the chain's contacts with grains (the bonds carry their bending elastically)"}
      contact_friction_deg: {type: number, minimum: 0, exclusiveMaximum: 90}
      density_kg_m3: {type: number, exclusiveMinimum: 0, maximum: 30000}
  materials:
    type: object
    additionalProperties: false
    properties:
      sand: {allOf: [{$ref: "#/$defs/granular_material"}, {required: [youngs_modulus_MPa, poisson_ratio, density_kg_m3, contact_normal_stiffness_N_per_m, contact_stiffness_ratio, contact_friction_deg, rolling_friction, rolling_stiffness_factor]}]}
      aggregate: {allOf: [{$ref: "#/$defs/granular_material"}, {required: [youngs_modulus_MPa, poisson_ratio, friction_angle_deg, density_kg_m3, contact_normal_stiffness_N_per_m, contact_stiffness_ratio, contact_friction_deg, rolling_friction, rolling_stiffness_factor]}]}
      encasement: {allOf: [{$ref: "#/$defs/encasement_material"}, {required: [tensile_stiffness_kN_per_m, tensile_strength_kN_per_m, shear_strength_kN_per_m, bending_stiffness_factor, rolling_friction, contact_friction_deg, density_kg_m3]}]}
  calibration:
    type: object
    additionalProperties: false
    properties:
      micro_parameters: {enum: [calibrated, config], description: "DEM micro-parameters from the biaxial calibration or as written in materials"}
      confining_stresses_kPa:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0, maximum: 10000}
      reference_confining_kPa: {type: number, exclusiveMinimum: 0, maximum: 10000}
      sample_particles: {type: integer, minimum: 50, maximum: 200000}
      sample_aspect_ratio: {type: number, minimum: 1, maximum: 4}
      inertial_number: {type: number, exclusiveMinimum: 0, maximum: 0.01, description: "quasi-static below ~1e-3"}
      max_axial_strain: {type: number, exclusiveMinimum: 0, maximum: 0.3}
      tolerance: {type: number, exclusiveMinimum: 0, maximum: 1}
      max_iterations: {type: integer, minimum: 1, maximum: 50}
      search_bounds:
        type: object
        additionalProperties: false
        required: [kn_N_per_m, ks_ratio, friction_deg]
        properties:
          kn_N_per_m: {type: array, minItems: 2, maxItems: 2, items: {type: number, exclusiveMinimum: 0}}
          ks_ratio: {type: array, minItems: 2, maxItems: 2, items: {type: number, exclusiveMinimum: 0, maximum: 10}}
          friction_deg: {type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0, exclusiveMaximum: 90}}
  columns:
    type: object
    additionalProperties: false
    properties:
      count_under_plate: {type: integer, minimum: 1, maximum: 50}
      spacing_mm: {type: number, exclusiveMinimum: 0}
  dem:
    type: object
    additionalProperties: false
    properties:
      local_damping: {type: number, minimum: 0, exclusiveMaximum: 1}
      timestep_safety: {type: number, exclusiveMinimum: 0, maximum: 1.2}
      encasement_mass_scale: {type: number, minimum: 1, maximum: 1000}
      aggregate_mass_scale: {type: number, minimum: 1, maximum: 1000}
      steps_per_cycle: {type: integer, minimum: 20, maximum: 1000000}
      steps_per_cycle_source: {enum: [calibration, config], description: "calibration: the runs take the step calibration's count (steps.json); config: dem.steps_per_cycle, no step calibration"}
      steps_per_cycle_candidates:
        type: array
        minItems: 2
        items: {type: integer, minimum: 20, maximum: 1000000}
      loading_protocol: {enum: [continuous, staged], description: "continuous: half-sine in steps_per_cycle steps; staged: force levels held to rest, needs staged_loading"}
      staged_loading:
        type: object
        additionalProperties: false
        properties:
          levels_per_half_cycle: {type: integer, minimum: 1, maximum: 100}
          ramp_steps: {type: integer, minimum: 1, maximum: 1000000}
          window_steps: {type: integer, minimum: 10, maximum: 1000000}
          rest_settlement_mm: {type: number, exclusiveMinimum: 0, maximum: 1.0}
          rest_fraction: {type: number, minimum: 0, maximum: 0.5, description: "0: the absolute tolerance rest_settlement_mm; > 0: this fraction of the level's own settlement, rest_settlement_mm its floor"}
          max_unbalanced_force: {type: number, exclusiveMinimum: 0, maximum: 1.0}
          max_steps_per_level: {type: integer, minimum: 10, maximum: 100000000, description: "at least window_steps"}
      step_calibration:
        type: object
        additionalProperties: false
        properties:
          cycles: {type: integer, minimum: 2, maximum: 1000, description: "cycles run at each candidate count"}
          accumulation_from_cycle: {type: integer, minimum: 1, maximum: 999, description: "the accumulated settlement is counted from this cycle's peak; less than cycles"}
      settle_steps: {type: integer, minimum: 0, maximum: 10000000}
      settle_unbalanced_force: {type: number, exclusiveMinimum: 0, maximum: 1}
      settle_max_factor: {type: integer, minimum: 1, maximum: 100, description: "a settle stops after this many times settle_steps"}
      zero_load_drift_limit_mm: {type: number, exclusiveMinimum: 0}
      zero_load_drift_max_windows: {type: integer, minimum: 1, maximum: 1000}
      stress_band_mm: {type: number, minimum: 1, maximum: 330}
      checkpoint_every_cycles: {type: integer, minimum: 1}
      threads: {type: integer, minimum: 1, maximum: 256}
      fine_record_cycles: {type: array, items: {type: integer, minimum: 1}}
      vtk: {type: boolean}
  theory:
    type: object
    additionalProperties: false
    properties:
      beta_R: {type: number, minimum: 0.5, maximum: 1.0, description: "paper: 0.5 to 1.0"}
      xi_R: {type: number, minimum: 0.5, maximum: 1.0, description: "paper: 0.5 to 1.0"}
      lambda: {type: number, exclusiveMinimum: 0, maximum: 1.0}
      cyclic_ratio_m:
        oneOf:
          - {type: number, exclusiveMinimum: 0, maximum: 1000}
          - {enum: [from_control, fit]}
      numeric_segments: {type: integer, minimum: 4, maximum: 5000}
      load_model: {enum: [plate_pressure, plate_force]}
      material_properties: {enum: [nominal, calibrated], description: "E, nu, phi of the theory: config.yaml's or the biaxial tests' measured values"}
  case:
    type: object
    additionalProperties: false
    required: [column_radius_mm, column_length_mm]
    properties:
      column_radius_mm: {type: [number, "null"], exclusiveMinimum: 0}
      column_length_mm: {type: [number, "null"], exclusiveMinimum: 0}
      remark: {type: string}
  scale_override:
    type: object
    additionalProperties: false
    properties:
      seeds: {$ref: "#/properties/seeds"}
      model: {$ref: "#/$defs/model"}
      plate: {$ref: "#/$defs/plate"}
      load: {$ref: "#/$defs/load"}
      packing: {$ref: "#/$defs/packing"}
      calibration: {$ref: "#/$defs/calibration"}
      columns: {$ref: "#/$defs/columns"}
      dem: {$ref: "#/$defs/dem"}
      theory: {$ref: "#/$defs/theory"}
      cases: {type: array, items: {type: string}, description: "subset of cases to run at this scale"}
