# GESC composite foundation under cyclic loading: every parameter of the study.
# Units are those the paper uses (mm, N, MPa, deg, Hz); the unit is in each key's name.
# The code converts to SI on reading (gesc/config.py). Validated against
# schemas/config.schema.yaml plus cross-field checks, before any job starts.

scale: quick                 # which entry of `scales` to run: smoke | quick | paper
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
  frequency_Hz: 1.0          # loading frequency of the paper (physical time is not simulated: quasi-static cycles)
  cycles: 1500               # number of load cycles in the paper

packing:                     # the sand packing, built once per (scale, seed) and cached
  particle_count: 22286      # number of sand particles (paper scale)
  sand_radius_min_mm: 1.0    # gradation: radii uniform in [min, max] (paper: 'a certain gradation', radii enlarged)
  sand_radius_max_mm: 2.0
  aggregate_radius_min_mm: 1.0   # column aggregate gradation, set on its own so columns stay resolved
  aggregate_radius_max_mm: 1.5
  encasement_radius_mm: 0.75     # radius of the bonded chain particles of the encasement
  min_area_fraction: 0.78    # the gradation and count must fill the box at least this densely ...
  max_area_fraction: 0.86    # ... and no more than a random 2D disc packing can reach
  deposit: frictional        # frictional | frictionless_first: how the packing settles under gravity

materials:
  sand:                      # paper §2.2 (macro targets of the biaxial calibration)
    youngs_modulus_MPa: 10.0 # E_s
    poisson_ratio: 0.3       # mu_s
    density_kg_m3: 2650.0    # grain density (not printed in the paper; quartz)
    contact_normal_stiffness_N_per_m: 1.0e+7   # micro kn ~ E_s t (used with `calibration.micro_parameters: config`)
    contact_stiffness_ratio: 0.5              # micro ks/kn
    contact_friction_deg: 26.6                # micro friction angle (tan = 0.5)
    # rolling resistance (README, 'Rolling resistance'): discs that roll freely let the ground creep
    # under a held load; the rolling moment is elastic (kr = alpha ks R1 R2) up to eta min(R1, R2) Fn
    rolling_friction: 0.1                     # eta (0.3 at this mu: a fifth of the delayed settlement and a step calibration pass
                                              # inside its run-to-run scatter, but sand phi 43-45 deg; 0.3 with mu lowered to keep
                                              # phi: more of it. README)
    rolling_stiffness_factor: 0.5             # alpha (2.0 arrests the creep too, at a 1.5x smaller dt: README)
    # warm start of the biaxial search: the quick scale's calibrated values with rolling resistance
    # (2026-12-15); the calibration still runs and checks every target
    calibration_start: {kn_N_per_m: 1.58e+7, ks_ratio: 0.42, friction_deg: 26.6}
  aggregate:
    youngs_modulus_MPa: 30.0 # E_a
    poisson_ratio: 0.25      # mu_a
    friction_angle_deg: 35.0 # phi_a, macro internal friction angle (Brauns, Eq 2; A of Eq 48)
    density_kg_m3: 2700.0
    contact_normal_stiffness_N_per_m: 3.0e+7   # ~ E_a t
    contact_stiffness_ratio: 0.5
    contact_friction_deg: 40.0                # raised friction: 'mechanical occlusal effect' of §2.1
    rolling_friction: 0.1                     # eta, as for the sand
    rolling_stiffness_factor: 0.5             # alpha
    calibration_start: {kn_N_per_m: 5.138e+7, ks_ratio: 0.655, friction_deg: 25.0}  # as for the sand
  encasement:                # bonded particle chain (parallel-bond-like)
    printed_linear_modulus: 2.0e+7     # as printed ('2e7 MPa'); read as Pa, see tensile_stiffness
    printed_stiffness_ratio: 1.0      # as printed, linear stiffness ratio kn/ks
    printed_bond_modulus: 1.0e+12      # as printed, unit not stated; not used directly
    # J = E* x (chain particle diameter) in PFC2D's linear model: 2e7 Pa x 1.5 mm = 30 kN/m
    tensile_stiffness_kN_per_m: 30.0  # geotextile tensile stiffness J (mapped to bond kn)
    tensile_strength_kN_per_m: 5.0    # ultimate tensile strength of the encasement (bond normal strength)
    shear_strength_kN_per_m: 5.0      # bond shear strength
    bending_stiffness_factor: 1.0     # alphaKr: bond moment stiffness relative to kn*R^2
    contact_friction_deg: 30.0        # friction of the chain against sand and aggregate
    rolling_friction: 0.1             # eta of the chain's contacts with the grains (bonds: elastic bending, no cap)
    density_kg_m3: 1000.0

calibration:                 # §2.2: numerical biaxial tests that set the micro-parameters (yade_scripts/biaxial.py)
  micro_parameters: calibrated   # foundation runs use results/<scale>/materials/*.json ('config': the values above)
  confining_stresses_kPa: [5.0, 10.0, 20.0]  # span the stresses in the model (plate 5.2 kPa, self-weight ~7 kPa at the base)
  reference_confining_kPa: 10.0  # E and nu are read at this confining stress
  sample_particles: 2000     # discs in the biaxial sample (of the scale's gradation)
  sample_aspect_ratio: 2.0   # sample height / width
  inertial_number: 1.0e-4    # sets the axial strain rate: I = rate d sqrt(rho/sigma3); measured: 1e-3 is not quasi-static here (README)
  max_axial_strain: 0.05     # shearing stops here (past the peak: 1.3-2.5 % measured)
  tolerance: 0.10            # every targeted macro value within +-10 % of its target
  max_iterations: 8          # search steps before the closest iteration is taken (and flagged)
  search_bounds: {kn_N_per_m: [1.0e+5, 1.0e+10], ks_ratio: [0.02, 1.0], friction_deg: [5.0, 80.0]}

columns:                     # arrangement of the encased stone columns under the plate (Fig 1)
  count_under_plate: 3       # a row of three columns under the plate: each unit cell is D/3 wide
  spacing_mm: 96.67          # centre-to-centre spacing (D/3, cells tile the plate)
  build: encased             # encased | material_swap (reference column: sand discs in the footprint become aggregate)

dem:                         # numerical settings of the YADE model (choices, stated in the README)
  local_damping: 0.7         # Cundall non-viscous damping in NewtonIntegrator
  timestep_safety: 1.0       # GlobalStiffnessTimeStepper safety factor (1.2 still stable, 1.5 not)
  encasement_mass_scale: 10.0  # chain particles' inertia scaled up so they do not set dt (weight kept)
  aggregate_mass_scale: 4.0    # aggregate inertia scaled up likewise (quasi-static; weight kept)
  steps_per_cycle: 1000      # steps per quasi-static load cycle (checked by the calibration run)
  # where the continuous runs take their steps per cycle from. calibration: the study's own step
  # calibration (steps_per_cycle.json); config: steps_per_cycle above, no step calibration run (for a count
  # a calibration found before, e.g. on a cluster; run.json and Table 2 say which)
  steps_per_cycle_source: calibration
  steps_per_cycle_candidates: [250, 500, 1000, 2000, 4000, 8000]  # searched in order by the step calibration, up to the first converged pair
  # continuous: each cycle's half-sine in steps_per_cycle steps (the step calibration's count);
  # staged: the half-sine as force levels, each held until the plate is at rest (README, 'The staged cycle')
  loading_protocol: continuous
  staged_loading:
    levels_per_half_cycle: 4   # m: levels F_peak sin(pi j / 2m), j = 1..2m (the peak is level m, the last is zero)
    ramp_steps: 1000           # steps from one level to the next (linear in time)
    window_steps: 1000         # the rest check: the plate moves at most rest_settlement_mm over this many steps ...
    rest_settlement_mm: 0.001  # ... (either way; with rest_fraction > 0 the floor of the tolerance) ...
    rest_fraction: 0           # ... or, when > 0, at most this fraction of the level's own settlement so far ...
    max_unbalanced_force: 0.01 # ... and YADE's unbalanced force ratio is at most this
    max_steps_per_level: 64000 # a level not at rest by then ends anyway (counted: stages.csv, run.json)
  step_calibration:          # a count passes when, against twice as many steps, both the peak after
    cycles: 10               #   this many cycles and the settlement accumulated from the peak of
    accumulation_from_cycle: 2  # this cycle to it are within 5 % (3 cycles were not enough: README)
  settle_steps: 4000         # minimum equilibration steps after building, before loading
  settle_unbalanced_force: 0.01  # ... and until YADE's unbalanced force ratio is below this
  settle_max_factor: 8       # ... or until settle_steps times this (the ratio is rarely reached: README)
  zero_load_drift_limit_mm: 0.02  # allowed plate drift under zero load per check window after equilibration
  zero_load_drift_max_windows: 60 # check windows (settle_steps/2 each) before loading starts anyway (flagged); quick C needs 44 (README)
  stress_band_mm: 25.0       # column-head stresses: averaged over this band below the head (README)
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
  material_properties: nominal   # E, nu, phi_a: 'nominal' (the values above, the paper's) or 'calibrated' (measured by the biaxial tests)
  reading: consistent        # reading of the printed Eqs: 'consistent' (equilibrium, one kernel) or 'as_printed' (theory/README.md, switches)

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
              aggregate_radius_min_mm: 1.5, aggregate_radius_max_mm: 2.1, encasement_radius_mm: 1.0}
    load: {cycles: 3}
    calibration: {sample_particles: 300, max_iterations: 2, inertial_number: 1.0e-3, max_axial_strain: 0.03}  # pipeline check only
    dem: {steps_per_cycle: 500, settle_steps: 2000, settle_unbalanced_force: 0.05, settle_max_factor: 3,
          checkpoint_every_cycles: 2,
          fine_record_cycles: [1], steps_per_cycle_candidates: [250, 500, 1000], zero_load_drift_max_windows: 2,
          step_calibration: {cycles: 3, accumulation_from_cycle: 1}}  # pipeline check only
  quick:                     # default: on 2 cores an estimated 10-20 h from nothing (the step calibration to 128,000 steps, README)
    packing: {particle_count: 4000, sand_radius_min_mm: 2.35, sand_radius_max_mm: 4.7,
              aggregate_radius_min_mm: 1.2, aggregate_radius_max_mm: 1.8, encasement_radius_mm: 0.9}
    load: {cycles: 10}         # 10, not 20: a cycle costs 64,000 steps (README)
    calibration: {sample_particles: 1000, max_iterations: 6}
    dem: {steps_per_cycle: 1000, checkpoint_every_cycles: 5, settle_steps: 2000,
          steps_per_cycle_candidates: [500, 1000, 2000, 4000, 8000, 16000, 32000, 64000, 128000]}  # to the first converged pair
  long:                      # the smoke model for all 1500 cycles: checks the extrapolation to 1500
    packing: *smoke_packing  # (make validate-extrapolation; config micro-parameters, each case's steps calibrated)
    load: {cycles: 1500}
    calibration: {micro_parameters: config}
    dem: {checkpoint_every_cycles: 25, fine_record_cycles: [1],  # steps: the Makefile passes each case's calibration
          steps_per_cycle_candidates: [1000, 2000, 4000, 8000, 16000, 32000]}  # full settle and drift check
    cases: [A, D]
  paper:                     # the paper's model: 22,286 particles, 1500 cycles
    packing: {particle_count: 22286}
    load: {cycles: 1500}
    dem: {steps_per_cycle: 4000, checkpoint_every_cycles: 25,
          steps_per_cycle_candidates: [16000, 32000, 64000]}  # finer grains than quick (not converged at 32,000, README): not fewer
