# The default model variant: config.yaml as it is. The sand is the densest random packing of its
# discs (grown and settled frictionless, then friction on: coordination 3.8), under a linear law
# with rolling resistance 0.1; the encasement is a membrane of discs joined by tension springs at
# the printed J. At the paper's 5.2 kPa it answers elastically: the control settles 1.1-1.3 times
# its elastic twin and recovers most of it on unloading (docs/validation/ground_state.md).
model_variant: dense_elastic
