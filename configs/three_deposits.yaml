# Three deposits (packing seeds 1-3) instead of one: every number of a study becomes a mean with
# its range over the deposits. Laid over config.yaml and a variant:
#   make study VARIANT=paper_regime CONFIGFILES=configs/three_deposits.yaml
seeds: [1, 2, 3]
