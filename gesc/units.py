"""Unit conversion at the edges: SI inside the code, the paper's units in config and tables."""
import math

MM = 1.0e-3          # m per mm
KPA = 1.0e3          # Pa per kPa
MPA = 1.0e6          # Pa per MPa
KN_PER_M = 1.0e3     # N/m per kN/m


def mm_to_m(x):
    return x * MM


def m_to_mm(x):
    return x / MM


def mpa_to_pa(x):
    return x * MPA


def pa_to_kpa(x):
    return x / KPA


def deg_to_rad(x):
    return math.radians(x)
