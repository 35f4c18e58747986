"""The paper's published numbers: inputs of its Table 3 route and values to compare with.

Reference data, not outputs: Table 1 (geometry), Table 2 (n from the DEM), Table 3 (r_e from
the bulge fit, the DEM settlement w_a and the theory settlement w). mm as printed.
"""

# load cycles of the paper's simulations (§2.1): the number Table 3's DEM settlements are after
PAPER_CYCLES = 1500

# case: (r_mm, l_mm)
TABLE1 = {"B": (7.5, 250.0), "C": (10.0, 250.0), "D": (12.5, 250.0), "E": (12.5, 150.0), "F": (12.5, 200.0)}

# case: pile-soil stress ratio n
TABLE2 = {"B": 3.91, "C": 7.07, "D": 9.2, "E": 4.91, "F": 6.26}

# case: (r_mm, re_mm, l_mm, w_dem_mm, w_theory_mm, err_pct as printed)
TABLE3 = {
    "B": (7.5, 11.20, 250.0, 11.62, 12.62, 8.6),
    "C": (10.0, 12.96, 250.0, 10.48, 10.82, 3.3),
    "E": (12.5, 13.91, 150.0, 11.54, 9.70, -16.0),
    "F": (12.5, 15.04, 200.0, 10.46, 10.89, 4.1),
    "D": (12.5, 14.84, 250.0, 9.29, 10.25, 10.3),
}
