# Every case run again at twice the model time per cycle (the rate band), not the default's control
# and D only:   make study CONFIGFILES=configs/rate_band_all_cases.yaml
dem:
  rate_band: true
