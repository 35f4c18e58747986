"""Post-processing of the DEM outputs into the paper's engineering quantities (venv side; no YADE)."""
