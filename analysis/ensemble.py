"""The seed ensemble: every per-run number becomes mean and sample standard deviation."""
import numpy as np
import pandas as pd


def ensemble(summaries):
    """DataFrame (one row per case) of mean and ``_sd`` of every numeric field over the seeds."""
    df = pd.DataFrame(summaries)
    numeric = [c for c in df.columns if c not in ("case", "scale", "seed") and pd.api.types.is_numeric_dtype(df[c])]
    rows = []
    for case, g in df.groupby("case", sort=True):
        row = {"case": case, "seeds": len(g)}
        for c in numeric:
            v = g[c].to_numpy(dtype=float)
            row[c] = float(np.nanmean(v)) if np.isfinite(v).any() else float("nan")
            row[c + "_sd"] = float(np.nanstd(v, ddof=1)) if np.isfinite(v).sum() > 1 else 0.0
        rows.append(row)
    return pd.DataFrame(rows)
