# The quick study at 64,000 steps per cycle, without its own step calibration (which costs 10-20 h
# on two cores from nothing, README): 64,000 is the count the step criterion accepted for quick D
# on 2026-12-16/17, from runs of the calibration's candidates made one by one (32,000 failed
# against 64,000; 64,000 met the criterion against 128,000 in the realization the calibration
# runs, not in a second one; README, "Quick D past 32,000 steps"). Each run.json records the source.
#   make study CONFIGFILES=overlays/quick_at_64000_steps.yaml
dem:
  steps_per_cycle_source: config
scales:
  quick:
    dem:
      steps_per_cycle: 64000
