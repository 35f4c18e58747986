"""The stress concentration ratio of a load increment, shared by the DEM's recorders and the analysis."""
import numpy as np


def increment_stress_ratio(pile_kPa, soil_kPa, pile_ref_kPa, soil_ref_kPa):
    """n of the change between a reference state and another: (sigma_c - sigma_c,ref) / (sigma_s - sigma_s,ref).

    The column's and the soil's vertical head stresses (any one unit; scalars or arrays). From rest
    before the load to the peak it is n of the load alone, what an elastic reference without
    self-weight gives (Balaam & Booker's cell, the elastic twin); from the peak to a lower load,
    swapping the two states, it is n of the unloading. NaN where the soil's change is not
    positive (the direction is the load's: the soil's stress grows from ``*_ref`` to the other).
    """
    ds = np.asarray(soil_kPa, dtype=float) - np.asarray(soil_ref_kPa, dtype=float)
    dc = np.asarray(pile_kPa, dtype=float) - np.asarray(pile_ref_kPa, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        n = np.where(ds > 0, dc / ds, np.nan)
    return float(n) if n.ndim == 0 else n
