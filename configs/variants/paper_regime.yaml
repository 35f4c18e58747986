# The paper's regime: the reading of the paper's unstated choices that comes closest to its regime
# by the screen (docs/regime.md), run as a whole study beside the default (dense_elastic):
#
#   make study VARIANT=paper_regime      (results/paper_regime/<scale>/)
#
# Each choice, with its reason:
# - the sand is poured with its friction, as PFC2D makes a "ball" assembly of a gradation: the
#   discs of the gradation are placed at random without overlap (here: grown frictionless to
#   their radii in the closed box), then settle under gravity with their contact friction on
#   (paper §2.1: "the 'ball' cell is used to generate the foundation soil according to a certain
#   gradation"; generating the balls and cycling them to rest under gravity is PFC2D's common
#   way to make a ground). The ground is looser than the default's densest random packing (area
#   fraction 0.81 against 0.82, coordination 3.4 against 3.8). Of the screen's grounds it is the
#   one whose first deposits come closest to the paper's regime: the control 30-41 times its
#   twin after 10 cycles, rising rapidly then gently, D 12-26 % below A and the gap growing
#   (docs/regime.md; PFC2D's radius expansion gave D as much as A in its first deposit).
# - the contact law is the default calibration's, made on the densest samples (paper §2.2 calibrates
#   E_s = 10 MPa and nu_s = 0.3 by biaxial tests and does not say how its samples were made). In
#   its own state this ground is softer and weaker: a sample made the same way gives E_s 3.1 MPa,
#   nu_s 0.55, phi_s 25 deg under the same law (docs/regime.md). So the variant's sand is not the
#   paper's E_s = 10 MPa in place: it is the reading in which the paper's ground and its samples
#   differ, the only one the screen found in the paper's regime.
# - everything else as the default: the linear law with rolling resistance 0.1 (rolling resistance
#   stands in for the angularity of real grains in a disc model, a common practice; the screen's
#   law_as_printed level measures what dropping it does), the membrane encasement at the printed J,
#   the rate band for the control and D (config.yaml's dem.rate_band).
model_variant: paper_regime
packing:
  deposit: frictional
dem:
  # one model time per cycle, the default study's and the screen's: 0.135 s. In this ground the
  # search does not converge within its candidates (0.0675 to 1.08 s): the first peak still rises
  # with the loading time and the plate's inertial number stays above the calibration's 1e-4,
  # because the ground yields (docs/regime.md, "The rate"). At 0.135 s the variant's cycles take
  # the default's steps; the rate band (A and D at 0.27 s) measures what the rate moves.
  steps_per_cycle_source: model_time
  cycle_model_time_s: 0.135
