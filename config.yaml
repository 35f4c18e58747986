# GESC composite foundation under cyclic loading: every parameter of the study.
# Units are those the paper uses (mm, N, MPa, deg, Hz); the unit is in each key's name.
# The code converts to SI on reading (gesc/config.py). Validated against
# schemas/config.schema.yaml plus cross-field checks, before any job starts.

# the model variant: dense_elastic (this file as it is) or one of configs/variants/ laid over it
# (`make study VARIANT=paper_regime`); a variant other than the default writes to results/<variant>/
model_variant: dense_elastic
scale: quick                 # which entry of `scales` to run: smoke | quick | long | paper
seeds: [1]                   # packing seeds; several seeds turn every number into mean ± sd

model:                       # paper §2.1
  width_mm: 600.0            # W, model width
  height_mm: 330.0           # H, model height
  cushion_thickness_mm: 30.0 # l1 (printed I_1), upper sand cushion, columns start below it
  underlying_layer_thickness_mm: 80.0  # l2 (printed I_2), underlying layer at the bottom
  # Out-of-plane thickness t of the plane model: PFC2D's discs have unit thickness, so the
  # paper's 1500 N act on a 290 mm x 1 m strip (5.2 kPa). (t = pi*D/4 = 227.8 mm, the thickness
  # at which the strip has the area of a circular plate of diameter D, gives 22.7 kPa: more
  # than the bearing capacity of the plane sand, which then fails under the plate.)
  out_of_plane_thickness_mm: 1000.0
  gravity_m_per_s2: 9.81     # self-weight is on in the DEM (the theory ignores it, assumption 2)

plate:                       # the rigid loading plate ('clump' in PFC2D)
  width_mm: 290.0            # D, loading plate width
  thickness_mm: 10.0         # visual/contact thickness of the rigid plate
  mass_kg: 5.0               # plate mass (per out-of-plane thickness t); small against 1500 N

load:                        # paper §2.1
  waveform: half_sine        # F(t) = F_peak * |sin(pi f t)|, one hump per cycle, never negative
  peak_load_N: 1500.0        # peak plate force
  frequency_Hz: 1.0          # the paper's loading frequency (cycles are quasi-static: docs/methods.md)
  cycles: 1500               # number of load cycles in the paper

packing:                     # the sand packing, built once per (scale, seed) and cached
  particle_count: 22286      # number of sand particles (paper scale)
  sand_radius_min_mm: 1.0    # sand radii uniform in [min, max]
  sand_radius_max_mm: 2.0
  aggregate_radius_min_mm: 1.0   # aggregate radii uniform in [min, max]
  aggregate_radius_max_mm: 1.5
  encasement_radius_mm: 0.75     # radius of the bonded chain particles of the encasement
  min_area_fraction: 0.78    # the gradation and count must fill the box at least this densely ...
  max_area_fraction: 0.86    # ... and no more than a random 2D disc packing can reach
  deposit: frictionless_first  # frictionless_first (as the biaxial samples) | frictional
  surface: levelled          # levelled (a lid presses the surface flat while it settles) | free
  levelling_pressure_kPa: 0.5  # the levelling lid's pressure

materials:
  sand:                      # paper §2.2 (macro targets of the biaxial calibration)
    youngs_modulus_MPa: 10.0 # E_s
    poisson_ratio: 0.3       # mu_s
    density_kg_m3: 2650.0    # grain density (not printed in the paper; quartz)
    contact_normal_stiffness_N_per_m: 1.0e+7   # micro kn, N/m (used with calibration.micro_parameters: config)
    contact_stiffness_ratio: 0.5              # micro ks/kn
    friction_angle_deg: 30.0 # phi_s: not printed; a loose sand's (E_s = 10 MPa), below phi_a (docs/methods.md)
    contact_friction_deg: 14.6                # micro friction angle (the calibration's)
    rolling_friction: 0.1                     # eta: rolling moment capped at eta min(R1, R2) Fn (docs/methods.md)
    rolling_stiffness_factor: 0.5             # alpha: rolling stiffness kr = alpha ks R1 R2
    # warm start of the biaxial search (the quick scale's calibrated values of 2026-12-22)
    calibration_start: {kn_N_per_m: 1.8784e+7, ks_ratio: 0.5208, friction_deg: 14.58}
  aggregate:
    youngs_modulus_MPa: 30.0 # E_a
    poisson_ratio: 0.25      # mu_a
    friction_angle_deg: 35.0 # phi_a, macro internal friction angle (Brauns, Eq 2; A of Eq 48)
    density_kg_m3: 2700.0
    contact_normal_stiffness_N_per_m: 3.0e+7   # ~ E_a t
    contact_stiffness_ratio: 0.5
    contact_friction_deg: 40.0                # micro friction, deg (raised: the 'occlusal effect' of §2.1)
    rolling_friction: 0.1                     # eta, as for the sand
    rolling_stiffness_factor: 0.5             # alpha
    calibration_start: {kn_N_per_m: 5.138e+7, ks_ratio: 0.655, friction_deg: 25.0}  # as for the sand
  encasement:                # bonded particle chain (parallel-bond-like)
    printed_linear_modulus: 2.0e+7     # as printed ('2e7 MPa'); read as Pa, see tensile_stiffness
    printed_stiffness_ratio: 1.0      # as printed, linear stiffness ratio kn/ks
    printed_bond_modulus: 1.0e+12      # as printed, unit not stated; not used directly
    # J = E* x (chain particle diameter) in PFC2D's linear model: 2e7 Pa x 1.5 mm = 30 kN/m
    tensile_stiffness_kN_per_m: 30.0  # geotextile tensile stiffness J (mapped to bond kn)
    tensile_strength_kN_per_m: 5.0    # ultimate tensile strength T_ult (bond normal strength)
    shear_strength_kN_per_m: 5.0      # bond shear strength
    bending_stiffness_factor: 1.0     # alphaKr: bond moment stiffness relative to kn*R^2
    contact_friction_deg: 30.0        # friction of the chain against sand and aggregate
    rolling_friction: 0.1             # eta of the chain's unbonded contacts with the grains
    density_kg_m3: 1000.0

calibration:                 # §2.2: the material calibration by biaxial tests (yade_scripts/biaxial.py)
  micro_parameters: calibrated   # calibrated (results/<scale>/materials/) | config (the values above)
  confining_stresses_kPa: [5.0, 10.0, 20.0]  # sigma_3 of the tests, kPa
  reference_confining_kPa: 10.0  # E and nu are read at this confining stress
  sample_particles: 2000     # discs in the biaxial sample (of the scale's gradation)
  sample_aspect_ratio: 2.0   # sample height / width
  inertial_number: 1.0e-4    # sets the axial strain rate: I = rate d sqrt(rho/sigma3)
  max_axial_strain: 0.05     # shearing stops here (past the peak: 1.3-2.5 % measured)
  tolerance: 0.10            # every targeted macro value within +-10 % of its target
  max_iterations: 8          # search steps before the closest iteration is taken (and flagged)
  search_bounds: {kn_N_per_m: [1.0e+5, 1.0e+10], ks_ratio: [0.02, 1.0], friction_deg: [5.0, 80.0]}

columns:                     # arrangement of the encased stone columns under the plate (Fig 1)
  count_under_plate: 3       # a row of three columns under the plate: each unit cell is D/3 wide
  spacing_mm: 96.67          # centre-to-centre spacing (D/3, cells tile the plate)
  build: encased_membrane    # encased_membrane | encased_grains | encased | encased_in_place | material_swap (docs/methods.md)
  consolidation: frictionless  # the swapped column settles frictionless under its own law first (docs/methods.md)

dem:                         # numerical settings of the YADE model (reasons: docs/methods.md)
  local_damping: 0.7         # Cundall non-viscous damping in NewtonIntegrator
  timestep_safety: 1.0       # GlobalStiffnessTimeStepper safety factor (1.2 still stable, 1.5 not)
  encasement_mass_scale: 10.0  # chain discs' inertia x this (weight kept), so that they do not set dt
  aggregate_mass_scale: 4.0    # aggregate inertia scaled up likewise (quasi-static; weight kept)
  steps_per_cycle: 1000      # steps per quasi-static load cycle (checked by the calibration run)
  # calibration: the runs take the search's model time per cycle (steps_per_cycle.json), each case
  # its count at its own time step; config: steps_per_cycle above; model_time: cycle_model_time_s
  steps_per_cycle_source: calibration
  cycle_model_time_s: 0.27   # model time per cycle where steps_per_cycle_source is model_time (one rate for every case)
  # the cases run again at twice the model time per cycle (how much the rate moves the answer): the
  # control and the widest, longest column; at quick the band moved every case's settlement by 1.1 %
  # or less when all six carried it (docs/results.md). `true`: every case (configs/rate_band_all_cases.yaml)
  rate_band: [A, D]
  # continuous: each half-sine in steps_per_cycle steps; staged: force levels, each held to rest
  loading_protocol: continuous
  staged_loading:
    levels_per_half_cycle: 4   # m: levels F_peak sin(pi j / 2m), j = 1..2m
    ramp_steps: 1000           # steps from one level to the next (linear in time)
    window_steps: 1000         # rest check: the plate moves at most rest_settlement_mm in this many steps ...
    rest_settlement_mm: 0.001  # ... (either way; the floor when rest_fraction > 0) ...
    rest_fraction: 0           # ... or, when > 0, this fraction of the level's own settlement ...
    max_unbalanced_force: 0.01 # ... and YADE's unbalanced force ratio is at most this
    max_steps_per_level: 64000 # a level not at rest by then ends anyway (counted)
  step_calibration:          # the search of the model time per cycle (steps_per_cycle_source: calibration):
    candidates_s: [0.0675, 0.135, 0.27, 0.54, 1.08]  # one cycle each, in order, each twice the one before;
    tolerance: 0.05          # the first whose first peak and n are within 5 % of its double's,
    inertial_number_limit: 1.0e-3  # ... the plate's peak inertial number quasi-static (I < 1e-3: GDR MiDi 2004, da Cruz et al. 2005),
    min_margin: 1.5          # ... each by a margin of 1.5 at least (its value at most 2/3 of its limit: no choice on a hair)
  settle_steps: 4000         # minimum equilibration steps after building, before loading
  settle_unbalanced_force: 0.01  # ... and until YADE's unbalanced force ratio is below this
  settle_max_factor: 8       # ... or until settle_steps times this
  zero_load_drift_limit_mm: 0.02  # allowed plate drift under zero load per check window after equilibration
  zero_load_drift_max_windows: 60 # check windows (settle_steps/2 each) before loading starts anyway (flagged)
  stress_band_mm: 25.0       # column-head stresses averaged over this band below the heads, mm
  checkpoint_every_cycles: 50
  threads: 1                 # OpenMP threads per case (cases run in parallel, one thread each)
  fine_record_cycles: [1, 2]  # cycles recorded step by step (Fig 7 inset)
  vtk: false                 # VTK snapshots for ParaView

theory:                      # paper §3-4
  beta_R: 0.65               # correction factor of soil settlement (Eqs 9, 12, 14)
  xi_R: 0.65                 # correction factor of pile settlement (Eqs 18, 19)
  lambda: 0.75               # correction coefficient of Eq 49
  cyclic_ratio_m: from_control   # m of Eq 1: a number, 'from_control' (case A) or 'fit'
  numeric_segments: 200      # segments of the numerical compatibility solution
  load_model: plate_pressure # how plate force and n become P and P_s (theory/load_model.py)
  material_properties: calibrated  # E, nu, phi_a: calibrated (the biaxial tests') | nominal (the paper's)
  reading: consistent        # consistent | as_printed (theory/README.md)

cases:                       # Table 1; adding a case is an entry here
  A: {column_radius_mm: null, column_length_mm: null, remark: "control group, pure sand"}
  B: {column_radius_mm: 7.5, column_length_mm: 250.0}
  C: {column_radius_mm: 10.0, column_length_mm: 250.0}
  D: {column_radius_mm: 12.5, column_length_mm: 250.0}
  E: {column_radius_mm: 12.5, column_length_mm: 150.0}
  F: {column_radius_mm: 12.5, column_length_mm: 200.0}

scales:                      # each overrides only what it must
  smoke:                     # CI: a few thousand particles, a few cycles, seconds per case
    packing: &smoke_packing {particle_count: 2500, sand_radius_min_mm: 3.0, sand_radius_max_mm: 6.0,
              aggregate_radius_min_mm: 1.5, aggregate_radius_max_mm: 2.1, encasement_radius_mm: 1.0,
              deposit: frictional}   # levelled, friction at once: a third of the CPU time
    load: {cycles: 3}
    calibration: {sample_particles: 300, max_iterations: 2, inertial_number: 1.0e-3, max_axial_strain: 0.03}  # pipeline check only
    dem: {steps_per_cycle: 500, settle_steps: 2000, settle_unbalanced_force: 0.05, settle_max_factor: 3,
          checkpoint_every_cycles: 2,
          fine_record_cycles: [1], zero_load_drift_max_windows: 2,
          cycle_model_time_s: 0.0675,  # a run without the search's file (the tests' runs): 4x quicker than 0.27
          step_calibration: {candidates_s: [0.005, 0.01, 0.02]}}  # pipeline check only
  quick:                     # default: 4,000 discs, 10 cycles at the searched model time (docs/performance.md)
    packing: {particle_count: 4000, sand_radius_min_mm: 2.35, sand_radius_max_mm: 4.7,
              aggregate_radius_min_mm: 1.2, aggregate_radius_max_mm: 1.8, encasement_radius_mm: 0.9}
    load: {cycles: 10}
    calibration: {sample_particles: 1000, max_iterations: 6}
    # one loading rate for every case: the search's model time per cycle, each case's count that
    # time over its own time step (docs/validation/rate.md, "Step count and rate")
    dem: {steps_per_cycle: 8000, checkpoint_every_cycles: 5, settle_steps: 2000}
  long:                      # the smoke model for all 1500 cycles: checks the extrapolation to 1500
    packing: *smoke_packing  # make validate-extrapolation: each case's own steps-per-cycle search
    load: {cycles: 1500}
    calibration: {micro_parameters: config}
    dem: {checkpoint_every_cycles: 25, fine_record_cycles: [1]}
    cases: [A, D]
  paper:                     # the paper's model: 22,286 particles, 1500 cycles (a cluster job: docs/performance.md)
    packing: {particle_count: 22286}
    load: {cycles: 1500}
    dem: {steps_per_cycle: 4000, steps_per_cycle_source: model_time, cycle_model_time_s: 0.27,
          rate_band: false, checkpoint_every_cycles: 25}   # the band would double 300 h a case
