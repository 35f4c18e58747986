# The screen of the paper's unstated choices: each factor alone from the default model, and the
# promising ones combined (docs/regime.md gives the table this makes).
#
#   make screen          (at the study's scale, config.yaml's `scale`) the single loadings of every level and seed, then 10 cycles where A
#                        settles more than `cycles_when_control_over_twin` times its elastic twin
#
# A level is a ground (how the sand deposit is made, and the sand's contact law it is made and
# loaded with) plus the settings of the build and the loading (`set`, config keys as `--set`
# takes them). Every level runs the control A and the column case D, unless it names its `cases`
# (the encasement levels change D only and read A from `control_from`). Each choice gives its
# reason: the paper's words, or PFC2D's common practice.
seeds: [1, 2, 3]
cases: [A, D]
single_loading_ramp_s: 0.27     # one slow loading to the peak and back (the model's quasi-static ramp)
rate_band_ramp_s: 0.135         # the control again at half the ramp time: how much the rate moves it
cycles: 10
cycle_model_time_s: 0.135       # the default study's model time per cycle at quick until 2026-12-25 (now its rate band's); kept, so that every level is cycled alike
cycles_when_control_over_twin: 5

# the sand's contact laws the grounds are made with
materials:
  calibrated: {}                # the default calibration (results/<scale>/materials/)
  sand_mu_0.5:                  # the friction a PFC2D user takes for a sand, mu = 0.5 (26.57 deg),
    sand_contact_friction_deg: 26.565   # kn and ks of the calibration kept; phi_s as it comes out
  # the calibrated sand tested on samples made as each ground is, to its area fraction (no search):
  # the ground's E_s, nu_s and phi_s in its own state (no ground is made with these)
  in_place_frictional:
    settings: [packing.deposit=frictional, calibration.sample_preparation=as_the_ground]
  in_place_expansion:
    settings: [packing.deposit=radius_expansion, calibration.sample_preparation=as_the_ground]
  in_place_expansion_0.80:
    settings: [packing.deposit=radius_expansion, packing.expansion_area_fraction=0.80,
               calibration.sample_preparation=as_the_ground]
  in_place_expansion_0.78:
    settings: [packing.deposit=radius_expansion, packing.expansion_area_fraction=0.78,
               calibration.sample_preparation=as_the_ground]

grounds:
  dense:                        # the default: grown and settled frictionless, then friction on
    packing: []
    materials: calibrated
  frictional:                   # grown frictionless, settled under gravity with friction on
    packing: [packing.deposit=frictional]
    materials: calibrated
  expansion:                    # PFC2D's radius expansion with friction, at the count's own porosity
    packing: [packing.deposit=radius_expansion]
    materials: calibrated
  expansion_0.80:               # ... to an area fraction of 0.80 (porosity 0.20)
    packing: [packing.deposit=radius_expansion, packing.expansion_area_fraction=0.80]
    materials: calibrated
  expansion_0.78:               # ... to 0.78 (porosity 0.22)
    packing: [packing.deposit=radius_expansion, packing.expansion_area_fraction=0.78]
    materials: calibrated
  dense_mu_0.5:                 # the default deposit under the sand of mu = 0.5
    packing: []
    materials: sand_mu_0.5
  expansion_mu_0.5:             # PFC2D's generation under the sand of mu = 0.5
    packing: [packing.deposit=radius_expansion]
    materials: sand_mu_0.5

# the contact law as the paper prints it: linear, no rolling resistance
no_rolling_resistance: &no_rolling   # (settings the levels below share)
  - materials.sand.rolling_friction=0
  - materials.aggregate.rolling_friction=0
  - materials.encasement.rolling_friction=0

levels:
  reference:                    # the default model
    ground: dense
  frictional_deposit:
    ground: frictional
  radius_expansion:
    ground: expansion
  radius_expansion_0.80:
    ground: expansion_0.80
  radius_expansion_0.78:
    ground: expansion_0.78
  law_as_printed:               # the paper's linear law: no rolling resistance
    ground: dense
    set: *no_rolling
  sand_mu_0.5:
    ground: dense_mu_0.5
  gravity_off:                  # the deposit's locked-in stress only: built and loaded without self-weight
    ground: dense
    set: [model.gravity_m_per_s2=0]
  bonded_chain:                 # the paper's encasement: a chain of bonded discs at the printed J
    ground: dense
    set: [columns.build=encased_grains]
    cases: [D]
    control_from: reference
  bonded_chain_10J:             # ... ten times as stiff
    ground: dense
    set: [columns.build=encased_grains, materials.encasement.tensile_stiffness_kN_per_m=300]
    cases: [D]
    control_from: reference
  bonded_chain_100J:            # ... a hundred times
    ground: dense
    set: [columns.build=encased_grains, materials.encasement.tensile_stiffness_kN_per_m=3000]
    cases: [D]
    control_from: reference
  pfc_reading:                  # the PFC2D user's reading combined: radius expansion, mu 0.5, no rolling
    ground: expansion_mu_0.5
    set: *no_rolling
