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
  model_variant: {type: string, pattern: "^[a-z][a-z0-9_]*$", description: "the name of the model variant (configs/variants/<name>.yaml lays its choices over this file): dense_elastic, the default, writes to results/<scale>/, another to results/<name>/<scale>/"}
  scale: {type: string, description: "name of an entry of `scales`"}
  seeds:
    description: "packing seeds; each seed is one realization of every case, several turn every number into mean ± sd over the seeds"
    type: array
    minItems: 1
    uniqueItems: true
    items: {type: integer, minimum: 0, maximum: 2147483647}
  model: {allOf: [{$ref: "#/$defs/model"}, {required: [width_mm, height_mm, cushion_thickness_mm, underlying_layer_thickness_mm, out_of_plane_thickness_mm, gravity_m_per_s2]}], description: "geometry of the plane model box (paper §2.1)"}
  plate: {allOf: [{$ref: "#/$defs/plate"}, {required: [width_mm, thickness_mm, mass_kg]}], description: "the rigid loading plate (the 'clump' of PFC2D)"}
  load: {allOf: [{$ref: "#/$defs/load"}, {required: [waveform, peak_load_N, frequency_Hz, cycles]}], description: "the cyclic plate load (paper §2.1)"}
  packing: {allOf: [{$ref: "#/$defs/packing"}, {required: [particle_count, sand_radius_min_mm, sand_radius_max_mm, aggregate_radius_min_mm, aggregate_radius_max_mm, encasement_radius_mm, min_area_fraction, max_area_fraction]}], description: "the sand packing and the particle sizes; the packing is built once per scale and seed"}
  materials: {allOf: [{$ref: "#/$defs/materials"}, {required: [sand, aggregate, encasement]}], description: "macro targets and contact micro-parameters of sand, aggregate and encasement (paper §2.2)"}
  calibration: {allOf: [{$ref: "#/$defs/calibration"}, {required: [micro_parameters, confining_stresses_kPa, reference_confining_kPa, sample_particles, sample_aspect_ratio, inertial_number, max_axial_strain, tolerance, max_iterations, search_bounds]}], description: "the biaxial material calibration that sets the sand's and the aggregate's micro-parameters (paper §2.2)"}
  columns: {allOf: [{$ref: "#/$defs/columns"}, {required: [count_under_plate, spacing_mm, build]}], description: "arrangement of the encased columns under the plate (Fig 1)"}
  dem: {description: "numerical settings of the YADE model: damping, time step, steps per cycle, loading protocol, settling, recorders", allOf: [{$ref: "#/$defs/dem"}, {required: [local_damping, timestep_safety, encasement_mass_scale, aggregate_mass_scale, steps_per_cycle, steps_per_cycle_source, cycle_model_time_s, loading_protocol, step_calibration, settle_steps, settle_unbalanced_force, settle_max_factor, zero_load_drift_limit_mm, zero_load_drift_max_windows, stress_band_mm, checkpoint_every_cycles, threads, fine_record_cycles, vtk]},
       {properties: {step_calibration: {required: [candidates_s, tolerance, inertial_number_limit, min_margin]},
                     staged_loading: {required: [levels_per_half_cycle, ramp_steps, window_steps, rest_settlement_mm, rest_fraction, max_unbalanced_force, max_steps_per_level]}}}]}
  theory: {allOf: [{$ref: "#/$defs/theory"}, {required: [beta_R, xi_R, lambda, cyclic_ratio_m, numeric_segments, load_model, material_properties]}], description: "constants and choices of the analytical settlement model (paper §3-4)"}
  cases:
    description: "the foundation cases of Table 1, by name; a new case is a new entry"
    type: object
    minProperties: 1
    propertyNames: {pattern: "^[A-Za-z][A-Za-z0-9_]*$"}
    additionalProperties: {$ref: "#/$defs/case"}
  scales:
    description: "named scales (smoke, quick, long, paper); each overrides only the keys it must"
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
      width_mm: {type: number, exclusiveMinimum: 0, maximum: 10000, description: "W, width of the model box, mm"}
      height_mm: {type: number, exclusiveMinimum: 0, maximum: 10000, description: "H, height of the model box, mm"}
      cushion_thickness_mm: {type: number, minimum: 0, maximum: 10000, description: "l1 (printed I_1), sand cushion above the column heads, mm"}
      underlying_layer_thickness_mm: {type: number, minimum: 0, maximum: 10000, description: "l2 (printed I_2), layer at the bottom of the box, mm"}
      out_of_plane_thickness_mm: {type: number, exclusiveMinimum: 0, maximum: 10000, description: "t, out-of-plane thickness of the plane model: sets the disc masses and the plate pressure, mm (PFC2D's unit thickness: 1000)"}
      gravity_m_per_s2: {type: number, minimum: 0, maximum: 100, description: "gravity of the DEM's self-weight, m/s² (the theory ignores self-weight)"}
      side_wall_friction_deg: {type: number, minimum: 0, maximum: 80, description: "friction angle of the discs against the two side walls, deg; absent: the sand's contact friction (the base and the plate keep it). 0 gives the smooth walls of a unit cell (python -m gesc.unit_cell)"}
  plate:
    type: object
    additionalProperties: false
    properties:
      width_mm: {type: number, exclusiveMinimum: 0, description: "D, width of the loading plate, mm"}
      thickness_mm: {type: number, exclusiveMinimum: 0, description: "thickness of the rigid plate body (contact geometry only), mm"}
      mass_kg: {type: number, exclusiveMinimum: 0, description: "mass of the plate per out-of-plane thickness t, kg"}
  load:
    type: object
    additionalProperties: false
    properties:
      waveform: {enum: [half_sine], description: "shape of a load cycle: half_sine, F(t) = F_peak |sin(pi f t)|, never negative"}
      peak_load_N: {type: number, exclusiveMinimum: 0, maximum: 1.0e+6, description: "F_peak, peak plate force, N"}
      frequency_Hz: {type: number, exclusiveMinimum: 0, maximum: 1000, description: "the paper's loading frequency, Hz; recorded only: the DEM applies quasi-static cycles, not physical time"}
      cycles: {type: integer, minimum: 1, maximum: 100000, description: "number of load cycles (paper: 1500)"}
  packing:
    type: object
    additionalProperties: false
    properties:
      particle_count: {type: integer, minimum: 100, maximum: 2000000, description: "number of sand discs in the box (paper: 22,286)"}
      sand_radius_min_mm: {type: number, exclusiveMinimum: 0, description: "smallest sand radius, mm; radii uniform between min and max"}
      sand_radius_max_mm: {type: number, exclusiveMinimum: 0, description: "largest sand radius, mm"}
      aggregate_radius_min_mm: {type: number, exclusiveMinimum: 0, description: "smallest aggregate radius, mm; set apart from the sand's so that the narrowest column stays resolved"}
      aggregate_radius_max_mm: {type: number, exclusiveMinimum: 0, description: "largest aggregate radius, mm"}
      encasement_radius_mm: {type: number, exclusiveMinimum: 0, description: "radius of the bonded chain discs of the encasement, mm"}
      min_area_fraction: {type: number, exclusiveMinimum: 0, maximum: 0.9069, description: "smallest area fraction the sand's count and gradation must give in the box (checked before any job)"}
      max_area_fraction: {type: number, exclusiveMinimum: 0, maximum: 0.9069, description: "largest area fraction allowed (a random plane disc packing reaches about 0.86)"}
      deposit: {enum: [frictional, frictionless_first, radius_expansion], description: "how the packing is made: frictional (grown frictionless, settled under gravity with friction on at once), frictionless_first (grown and settled frictionless, then friction on: the biaxial samples' way) or radius_expansion (PFC2D's generation at a stated porosity: radii multiplied so that the discs cover expansion_area_fraction of the box, grown with the sand's contact friction on, then settled under gravity with friction)"}
      expansion_area_fraction: {type: number, minimum: 0.70, maximum: 0.86, description: "the area fraction (1 - porosity) of the closed box that the radius expansion grows the discs to (packing.deposit: radius_expansion); the radii of the gradation are multiplied by sqrt(this / the count's own fraction); optional: without it the radius expansion grows the gradation's own radii (the count's fraction)"}
      surface: {enum: [free, levelled], description: "the deposit's surface: free (the lid removed before the deposit settles; the surface keeps a relief of about a grain) or levelled (the lid stays on, free to move down at levelling_pressure_kPa, until the deposit is at rest: the top layer is flat and the plate bears on all of it)"}
      levelling_pressure_kPa: {type: number, exclusiveMinimum: 0, maximum: 100, description: "pressure of the levelling lid on the deposit's surface, kPa (packing.surface: levelled)"}
  granular_material:
    type: object
    additionalProperties: false
    properties:
      youngs_modulus_MPa: {type: number, exclusiveMinimum: 0, maximum: 1.0e+6, description: "E, macro Young's modulus: a target of the biaxial calibration and the theory's E, MPa"}
      poisson_ratio: {type: number, minimum: 0, exclusiveMaximum: 0.5, description: "nu, macro Poisson's ratio: a calibration target and the theory's nu"}
      friction_angle_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90, description: "phi, macro friction angle, degrees: a target of the biaxial calibration where given (the aggregate's phi_a of Eq 2; the paper prints none for the sand, docs/methods.md gives the reason for its value)"}
      density_kg_m3: {type: number, exclusiveMinimum: 0, maximum: 30000, description: "grain density, kg/m³"}
      contact_normal_stiffness_N_per_m: {type: number, exclusiveMinimum: 0, description: "kn, contact normal stiffness of two discs of the gradation's mean radius, N/m (used with calibration.micro_parameters: config)"}
      contact_stiffness_ratio: {type: number, exclusiveMinimum: 0, maximum: 10, description: "ks/kn, contact shear over normal stiffness"}
      contact_friction_deg: {type: number, minimum: 0, exclusiveMaximum: 90, description: "contact (Coulomb) friction angle, degrees"}
      rolling_friction: {type: number, minimum: 0, maximum: 2, description: "eta: largest rolling moment = eta min(R1, R2) Fn (0: discs roll freely)"}
      rolling_stiffness_factor: {type: number, minimum: 0, maximum: 100, description: "alpha: rolling stiffness kr = alpha ks R1 R2"}
      calibration_start:
        type: object
        additionalProperties: false
        description: "start of the biaxial calibration's search (default: the contact values above)"
        properties:
          kn_N_per_m: {type: number, exclusiveMinimum: 0, description: "kn at which the search starts, N/m"}
          ks_ratio: {type: number, exclusiveMinimum: 0, maximum: 10, description: "ks/kn at which the search starts"}
          friction_deg: {type: number, minimum: 0, exclusiveMaximum: 90, description: "contact friction at which the search starts, degrees"}
  encasement_material:
    type: object
    additionalProperties: false
    properties:
      printed_linear_modulus: {type: number, description: "the wrapping's linear modulus as printed ('2e7 MPa'); recorded, read as Pa in tensile_stiffness_kN_per_m"}
      printed_stiffness_ratio: {type: number, description: "the wrapping's linear stiffness ratio kn/ks as printed; recorded"}
      printed_bond_modulus: {type: number, description: "the bond modulus as printed (unit not stated); recorded, not used"}
      tensile_stiffness_kN_per_m: {type: number, exclusiveMinimum: 0, maximum: 1.0e+5, description: "J, tensile stiffness of the geosynthetic, kN/m; a chain bond gets kn = J t / (2 r_g)"}
      tensile_strength_kN_per_m: {type: number, exclusiveMinimum: 0, maximum: 1.0e+4, description: "T_ult, tensile strength of the encasement, kN/m; bond normal strength T_ult t"}
      shear_strength_kN_per_m: {type: number, exclusiveMinimum: 0, maximum: 1.0e+4, description: "shear strength of a chain bond, kN/m (times t)"}
      bending_stiffness_factor: {type: number, minimum: 0, maximum: 100, description: "bond moment stiffness relative to kn R² (YADE's alphaKr)"}
      rolling_friction: {type: number, minimum: 0, maximum: 2, description: "eta of the chain's contacts with grains (the bonds carry their bending elastically)"}
      contact_friction_deg: {type: number, minimum: 0, exclusiveMaximum: 90, description: "friction of the chain against sand and aggregate, degrees"}
      density_kg_m3: {type: number, exclusiveMinimum: 0, maximum: 30000, description: "density of the chain discs, kg/m³"}
  materials:
    type: object
    additionalProperties: false
    properties:
      sand: {allOf: [{$ref: "#/$defs/granular_material"}, {required: [youngs_modulus_MPa, poisson_ratio, density_kg_m3, contact_normal_stiffness_N_per_m, contact_stiffness_ratio, contact_friction_deg, rolling_friction, rolling_stiffness_factor]}], description: "the foundation sand (E_s, nu_s of §2.2)"}
      aggregate: {allOf: [{$ref: "#/$defs/granular_material"}, {required: [youngs_modulus_MPa, poisson_ratio, friction_angle_deg, density_kg_m3, contact_normal_stiffness_N_per_m, contact_stiffness_ratio, contact_friction_deg, rolling_friction, rolling_stiffness_factor]}], description: "the column aggregate (E_a, nu_a, phi_a of §2.2)"}
      encasement: {allOf: [{$ref: "#/$defs/encasement_material"}, {required: [tensile_stiffness_kN_per_m, tensile_strength_kN_per_m, shear_strength_kN_per_m, bending_stiffness_factor, rolling_friction, contact_friction_deg, density_kg_m3]}], description: "the geosynthetic encasement: a chain of discs bonded to their neighbours"}
  calibration:
    type: object
    additionalProperties: false
    properties:
      micro_parameters: {enum: [calibrated, config], description: "DEM micro-parameters from the biaxial calibration or as written in materials"}
      confining_stresses_kPa:
        description: "sigma_3 of the biaxial tests, kPa; they span the stresses in the model"
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0, maximum: 10000}
      reference_confining_kPa: {type: number, exclusiveMinimum: 0, maximum: 10000, description: "sigma_3 at which E and nu are read, kPa"}
      sample_particles: {type: integer, minimum: 50, maximum: 200000, description: "discs in a biaxial sample (of the scale's gradation)"}
      sample_aspect_ratio: {type: number, minimum: 1, maximum: 4, description: "sample height over width"}
      sample_preparation: {enum: [frictionless, as_the_ground], description: "how the sand's biaxial samples are made: frictionless (grown and compacted without friction: the densest state; the default) or as_the_ground (the way packing.deposit makes the ground: frictional compaction for `frictional`; growth and compaction with the start friction to the ground's area fraction for `radius_expansion`), so that the sample is calibrated in the ground's state; the aggregate's are always frictionless (the columns are filled so)"}
      inertial_number: {type: number, exclusiveMinimum: 0, maximum: 0.01, description: "quasi-static below ~1e-3"}
      max_axial_strain: {type: number, exclusiveMinimum: 0, maximum: 0.3, description: "axial strain at which the shearing stops"}
      tolerance: {type: number, exclusiveMinimum: 0, maximum: 1, description: "relative tolerance of every targeted macro value (0.10: within ±10 %)"}
      max_iterations: {type: integer, minimum: 1, maximum: 50, description: "search steps before the closest iteration is taken and flagged converged: false"}
      search_bounds:
        description: "bounds of the searched micro-parameters, each [low, high]"
        type: object
        additionalProperties: false
        required: [kn_N_per_m, ks_ratio, friction_deg]
        properties:
          kn_N_per_m: {type: array, minItems: 2, maxItems: 2, items: {type: number, exclusiveMinimum: 0}, description: "[low, high] of kn, N/m"}
          ks_ratio: {type: array, minItems: 2, maxItems: 2, items: {type: number, exclusiveMinimum: 0, maximum: 10}, description: "[low, high] of ks/kn"}
          friction_deg: {type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0, exclusiveMaximum: 90}, description: "[low, high] of the contact friction, degrees"}
  columns:
    type: object
    additionalProperties: false
    properties:
      count_under_plate: {type: integer, minimum: 1, maximum: 50, description: "number of columns in the row under the plate"}
      spacing_mm: {type: number, exclusiveMinimum: 0, description: "centre-to-centre spacing of the columns, mm (D/3: three unit cells tile the plate)"}
      consolidation: {enum: [none, frictionless], description: "none: a swapped column (material_swap, encased_membrane) keeps the deposit's contacts; frictionless: its discs first settle frictionless under the aggregate's contact law, then get their friction (as the calibration samples are compacted); optional, default none"}
      hoop: {enum: [none, ties], description: "none: the membrane (encased_membrane) confines the column only by its bending and its tie at the bottom, as a plane sheet does; ties: each left-edge disc of the membrane is tied to the right edge at its height by a spring of stiffness J h t / (2 r^2), the radial pressure J u / r^2 of the sheet's hoop tension over its height h (membrane.hoop_ties); optional, default none"}
      installation_expansion: {type: number, minimum: 0, maximum: 0.01, description: "the consolidated swapped column's compaction at installation (material_swap, encased_membrane with consolidation frictionless): its discs grow by this radial strain, frictionless, with the ground free to move, before they get their friction (a cavity expansion that raises the lateral stress around the column); optional, default 0 (none)"}
      build:
        enum: [encased, encased_in_place, encased_grains, encased_membrane, material_swap]
        description: "how a column enters the ground: encased (sand cleared, bonded chain, aggregate grown in);
          encased_in_place (the sand discs inside the footprint take the aggregate's contact parameters, as in
          material_swap, and the bonded chain is laid in a band one chain disc wide cleared along the footprint's
          edge and bottom, the sand reaching into the band shrunk towards its far side; no regrowth); encased_grains
          (no disc moved: a U path of touching ground discs along the footprint's sides and bottom becomes the
          bonded encasement, with the printed sheet's axial and bending stiffness per unit length, and the
          footprint's other discs take the aggregate's contact parameters); encased_membrane (the material swap's
          column, and a membrane of axial springs, the sheet's J, through a U path of the ground's discs along the
          footprint's sides and bottom, in parallel with their contacts: every disc keeps its material); or
          material_swap (the reference column: the footprint's sand discs take the aggregate's contact
          parameters; no clearing, chain or growth)"
  dem:
    type: object
    additionalProperties: false
    properties:
      local_damping: {type: number, minimum: 0, exclusiveMaximum: 1, description: "Cundall's non-viscous local damping of the loading (YADE's NewtonIntegrator)"}
      timestep_safety: {type: number, exclusiveMinimum: 0, maximum: 1.2, description: "safety factor of YADE's GlobalStiffnessTimeStepper; dt is frozen after the build"}
      encasement_mass_scale: {type: number, minimum: 1, maximum: 1000, description: "factor on the chain discs' mass and inertia, so that they do not set dt (their weight is kept)"}
      aggregate_mass_scale: {type: number, minimum: 1, maximum: 1000, description: "factor on the aggregate discs' mass and inertia, likewise"}
      steps_per_cycle: {type: integer, minimum: 20, maximum: 1000000, description: "steps per continuous load cycle where no step calibration gives them (steps_per_cycle_source: config, or a run by hand)"}
      steps_per_cycle_source: {enum: [calibration, config, model_time], description: "calibration: the runs take the search's model time per cycle (steps_per_cycle.json), each case its count at its own time step; config: dem.steps_per_cycle, no step calibration; model_time: every case is loaded at dem.cycle_model_time_s of model time per cycle, its count that time over its own time step"}
      cycle_model_time_s: {type: number, exclusiveMinimum: 0, maximum: 100, description: "model time of one load cycle, s, where steps_per_cycle_source is model_time: the count of a case is this over its frozen time step (rounded to an even number), so that every case is loaded at one rate"}
      rate_band: {oneOf: [{type: boolean}, {type: array, items: {type: string}, uniqueItems: true}], description: "true: every case is loaded a second time at twice the model time per cycle (continuous cycles), and Table 3 gives its accumulation and 1500-cycle extrapolation beside the study's; a list of case names: those cases only (e.g. [A, D], the control and one column case); false or []: none"}
      loading_protocol: {enum: [continuous, staged], description: "continuous: half-sine in steps_per_cycle steps; staged: force levels held to rest, needs staged_loading"}
      staged_loading:
        description: "settings of the staged protocol (loading_protocol: staged)"
        type: object
        additionalProperties: false
        properties:
          levels_per_half_cycle: {type: integer, minimum: 1, maximum: 100, description: "m: force levels F_peak sin(pi j / 2m), j = 1..2m; the peak is level m, the last is zero"}
          ramp_steps: {type: integer, minimum: 1, maximum: 1000000, description: "steps from one level to the next (linear in time)"}
          window_steps: {type: integer, minimum: 10, maximum: 1000000, description: "steps over which the plate's movement is checked for rest"}
          rest_settlement_mm: {type: number, exclusiveMinimum: 0, maximum: 1.0, description: "largest plate movement over a window at rest, either way, mm (with rest_fraction > 0: the tolerance's floor)"}
          rest_fraction: {type: number, minimum: 0, maximum: 0.5, description: "0: the absolute tolerance rest_settlement_mm; > 0: this fraction of the level's own settlement, rest_settlement_mm its floor"}
          max_unbalanced_force: {type: number, exclusiveMinimum: 0, maximum: 1.0, description: "largest YADE unbalanced-force ratio at rest"}
          max_steps_per_level: {type: integer, minimum: 10, maximum: 100000000, description: "at least window_steps"}
      step_calibration:
        description: "the search of the model time per cycle (steps_per_cycle_source: calibration): the shortest candidate whose first-peak settlement and n are within tolerance of twice its time, at a plate's peak inertial number at most inertial_number_limit, each by at least min_margin (gesc/rate_choice.py)"
        type: object
        additionalProperties: false
        properties:
          candidates_s:
            description: "model times per cycle tried in order, s, each twice the one before"
            type: array
            minItems: 2
            items: {type: number, exclusiveMinimum: 0, maximum: 100}
          tolerance: {type: number, exclusiveMinimum: 0, maximum: 0.5, description: "largest relative change of the first peak and of n against twice the time"}
          inertial_number_limit: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: "largest peak inertial number of the plate's loading: the quasi-static bound of dense granular flow, about 1e-3 (GDR MiDi 2004; da Cruz et al. 2005)"}
          min_margin: {type: number, minimum: 1, maximum: 100, description: "each criterion's limit over the candidate's value must be at least this (1: on the limit passes)"}
      settle_steps: {type: integer, minimum: 0, maximum: 10000000, description: "minimum steps of each settling stage of the build; a zero-load drift window is half of it"}
      settle_unbalanced_force: {type: number, exclusiveMinimum: 0, maximum: 1, description: "a settling stage may end once YADE's unbalanced-force ratio is below this"}
      settle_max_factor: {type: integer, minimum: 1, maximum: 100, description: "a settle stops after this many times settle_steps"}
      zero_load_drift_limit_mm: {type: number, exclusiveMinimum: 0, description: "largest plate drift under zero load per check window before loading starts, mm"}
      zero_load_drift_max_windows: {type: integer, minimum: 1, maximum: 1000, description: "check windows before loading starts anyway (then run.json has zero_load_drift_ok: false)"}
      stress_band_mm: {type: number, minimum: 1, maximum: 330, description: "depth of the band below the column-head level over which pile and soil stresses are averaged, mm"}
      checkpoint_every_cycles: {type: integer, minimum: 1, description: "cycles between checkpoints; a killed run resumes from the last"}
      threads: {type: integer, minimum: 1, maximum: 256, description: "OpenMP threads per DEM job"}
      fine_record_cycles: {type: array, items: {type: integer, minimum: 1}, description: "cycles recorded 32 times within the cycle (fine.csv, Fig 7's inset)"}
      vtk: {type: boolean, description: "write VTK snapshots for ParaView"}
  theory:
    type: object
    additionalProperties: false
    properties:
      beta_R: {type: number, minimum: 0.5, maximum: 1.0, description: "paper: 0.5 to 1.0"}
      xi_R: {type: number, minimum: 0.5, maximum: 1.0, description: "paper: 0.5 to 1.0"}
      lambda: {type: number, exclusiveMinimum: 0, maximum: 1.0, description: "lambda, correction coefficient of Eq 49 (w1 = lambda w12)"}
      cyclic_ratio_m:
        description: "m of Eq 1: a number; from_control (case A: its DEM settlement after the last cycle over its elastic settlement in the theory, w1 + w2 + w3 of the unreinforced ground); or fit (least squares over the column cases)"
        oneOf:
          - {type: number, exclusiveMinimum: 0, maximum: 1000}
          - {enum: [from_control, fit]}
      numeric_segments: {type: integer, minimum: 4, maximum: 5000, description: "segments of the numerical solution of the compatibility problem (theory/numeric.py)"}
      load_model: {enum: [plate_pressure, plate_force], description: "how plate force and n become P and P_s (theory/load_model.py): plate_pressure, or plate_force (an upper bound)"}
      material_properties: {enum: [nominal, calibrated], description: "E, nu, phi of the theory: config.yaml's or the biaxial tests' measured values"}
      reading: {enum: [consistent, as_printed], default: consistent, description: "reading of the printed equations (theory/readings.py, theory/README.md): consistent (equilibrium, one kernel) or as_printed (the print wherever it is dimensionally consistent)"}
  case:
    type: object
    additionalProperties: false
    required: [column_radius_mm, column_length_mm]
    properties:
      column_radius_mm: {type: [number, "null"], exclusiveMinimum: 0, description: "r, column radius, mm; null for the control"}
      column_length_mm: {type: [number, "null"], exclusiveMinimum: 0, description: "l, column length, mm; null for the control"}
      remark: {type: string, description: "free text"}
      encasement:
        description: "this case's own encasement keys (e.g. tensile_stiffness_kN_per_m: a study of J is a few cases), merged over materials.encasement for this case's DEM runs; the aggregate is calibrated once per study, so its keys are not per case"
        $ref: "#/$defs/encasement_material"
  scale_override:
    type: object
    additionalProperties: false
    properties:
      seeds: {$ref: "#/properties/seeds", description: "the scale's own packing seeds"}
      model: {$ref: "#/$defs/model", description: "keys of `model` this scale overrides"}
      plate: {$ref: "#/$defs/plate", description: "keys of `plate` this scale overrides"}
      load: {$ref: "#/$defs/load", description: "keys of `load` this scale overrides"}
      packing: {$ref: "#/$defs/packing", description: "keys of `packing` this scale overrides"}
      calibration: {$ref: "#/$defs/calibration", description: "keys of `calibration` this scale overrides"}
      columns: {$ref: "#/$defs/columns", description: "keys of `columns` this scale overrides"}
      dem: {$ref: "#/$defs/dem", description: "keys of `dem` this scale overrides"}
      theory: {$ref: "#/$defs/theory", description: "keys of `theory` this scale overrides"}
      cases: {type: array, items: {type: string}, description: "subset of cases to run at this scale"}
