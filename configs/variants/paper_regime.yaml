# The paper's regime: the reading of the paper's unstated choices that comes closest to its regime
# by the screen (docs/regime.md), run as a whole study beside the default (dense_elastic):
#
#   make study VARIANT=paper_regime      (results/paper_regime/<scale>/)
#
# Each choice, with its reason:
# - the sand is made as PFC2D makes a "ball" assembly of a gradation: the radii are grown in place
#   with the sand's contact friction on, then settle under gravity with friction (paper §2.1: "the
#   'ball' cell is used to generate the foundation soil according to a certain gradation"; radius
#   expansion with friction is PFC2D's common way to generate a granular ground). Grown to the
#   gradation's own radii (the count's area fraction), the ground is looser than the default's
#   densest random packing (area fraction about 0.80 against 0.82, coordination 3.3 against 3.8).
# - the sand's biaxial samples are made the same way, to the ground's area fraction, so that E_s,
#   nu_s (calibrated to the paper's 10 MPa and 0.3) are the ground's in its own state.
# - everything else as the default: the linear law with rolling resistance 0.1 (rolling resistance
#   stands in for the angularity of real grains in a disc model, a common practice; the screen's
#   law_as_printed level measures what dropping it does), the membrane encasement at the printed J.
model_variant: paper_regime
packing:
  deposit: radius_expansion
calibration:
  sample_preparation: as_the_ground
dem:
  # the rate band for the control and one column case (the widest, longest: Table 3 says which
  # cases carry one), so that three deposits of the six cases fit in a working day at quick
  rate_band: [A, D]
