"""The columns of the DEM's output files: one definition for the writer (YADE) and the reader (analysis)."""

HISTORY_COLUMNS = ["cycle", "settlement_peak_mm", "settlement_residual_mm", "plate_force_N", "pile_stress_kPa",
                   "soil_stress_kPa", "stress_ratio", "encasement_load_share", "broken_bonds", "elapsed_s",
                   "pile_stress_unloaded_kPa", "soil_stress_unloaded_kPa"]
# written since 2026-12-22: a history.csv of an earlier run lacks them and reads them as NaN
HISTORY_COLUMNS_ADDED = ["pile_stress_unloaded_kPa", "soil_stress_unloaded_kPa"]
FINE_COLUMNS = ["cycle", "step_in_cycle", "phase", "plate_force_N", "settlement_mm", "pile_stress_kPa",
                "soil_stress_kPa"]
ENCASEMENT_COLUMNS = ["cycle", "id", "column", "side", "index", "x_mm", "y_mm"]
STAGE_COLUMNS = ["cycle", "level", "phase", "plate_force_N", "settlement_mm", "level_steps", "cycle_steps", "at_rest",
                 "unbalanced_force", "rest_tolerance_mm"]

# where a case's rate-band run (dem.rate_band: the same case at twice the model time per cycle)
# lies, beside the run: results/<scale>/dem/<case>/seed<k>/<RATE_BAND_DIR>/
RATE_BAND_DIR = "twice_the_time"
