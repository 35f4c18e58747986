"""Analytical settlement model of a GESC composite foundation under cyclic load (paper §3-4).

Pure functions, SI units. See theory/README.md for the equations, the two readings of the print
(``consistent`` and ``as_printed``, theory/readings.py), and the two solution routes (closed form,
numerical collocation).
"""
from .bulging import bulging_length, equivalent_radius
from .case import FoundationCase, case_from_config, pile_soil_unit, settlement_terms
from .design_methods import (balaam_booker_plane_cell, balaam_booker_unit_cell, priebe_improvement_factor,
                             priebe_stress_ratio)
from .load_model import column_and_soil_load, plate_pressure, replacement_ratio, stress_split
from .numeric import solve_compatibility
from .problem import PileSoilUnit
from .readings import AS_PRINTED, CONSISTENT, READINGS, Reading, get_reading
from .settlement import cyclic_ratio_fit, cyclic_ratio_from_control, cyclic_ratio_giving_back, total_settlement

__all__ = [
    "bulging_length", "equivalent_radius", "FoundationCase", "case_from_config", "pile_soil_unit",
    "settlement_terms", "balaam_booker_unit_cell", "balaam_booker_plane_cell", "priebe_improvement_factor", "priebe_stress_ratio",
    "column_and_soil_load", "plate_pressure", "replacement_ratio", "stress_split", "solve_compatibility",
    "PileSoilUnit", "cyclic_ratio_fit", "cyclic_ratio_from_control", "cyclic_ratio_giving_back", "total_settlement",
    "AS_PRINTED", "CONSISTENT", "READINGS", "Reading", "get_reading",
]
