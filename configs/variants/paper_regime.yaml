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
#   gradation's own radii, the ground is looser than the default's densest random packing (area
#   fraction about 0.80 against 0.82, coordination 3.3 against 3.8).
# - the contact law is the default calibration's, made on the densest samples (paper §2.2 calibrates
#   E_s = 10 MPa and nu_s = 0.3 by biaxial tests and does not say how its samples were made). In
#   its own state this ground is softer and weaker: a sample made the same way gives E_s 0.87 MPa,
#   nu_s 0.39, phi_s 20 deg under the same law, and no contact stiffness within reach gives it
#   10 MPa (docs/regime.md: the search in that state). So the variant's sand is not the paper's
#   E_s = 10 MPa in place: it is the paper's reading in which its ground and its samples differ.
# - everything else as the default: the linear law with rolling resistance 0.1 (rolling resistance
#   stands in for the angularity of real grains in a disc model, a common practice; the screen's
#   law_as_printed level measures what dropping it does), the membrane encasement at the printed J.
model_variant: paper_regime
packing:
  deposit: radius_expansion
dem:
  # the rate band for the control and one column case (the widest and longest), so that three
  # deposits of the six cases fit in a working day at quick
  rate_band: [A, D]
