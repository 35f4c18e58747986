"""Numerical solution of the pile-soil compatibility problem (Eqs 9-27), without the closed forms.

The column (bulging zone 0..l0 at radius r_e, the rest at r) is cut into N segments with an
unknown, piecewise-constant skin friction tau_j each, plus the unknown base reaction P_R.
At each segment's midpoint y_i the soil settlement (Eq 17: base reaction, friction rings,
soil load, all through the kernels of theory/kernels.py with beta_R) must equal the column's
settlement (Eq 22: settlement of the soil under the base with xi_R, plus the compression of
Eq 21 between y_i and the base), Eq 27; and the column head force must be carried,
P = sum 2 pi rho_j tau_j ds_j + P_R (Eqs 23-26). That is N + 1 linear equations in N + 1
unknowns. Friction kernels are integrated over each segment with Gauss-Legendre, split at
the collocation point where it lies inside (the kernel has a kink at zero distance).
"""
import math
from dataclasses import dataclass

import numpy as np

from .kernels import base_reaction_settlement, friction_ring_settlement, soil_load_settlement


@dataclass
class NumericSolution:
    """depth_edges (m, N+1); friction (Pa, N); base_force P_R (N); head_settlement w12(0) (m);
    soil_head_settlement w11 at the head (m); axial_force at the edges (N)."""
    depth_edges: np.ndarray
    radius: np.ndarray
    friction: np.ndarray
    base_force: float
    head_settlement: float
    soil_head_settlement: float
    axial_force: np.ndarray

    @property
    def midpoints(self):
        return 0.5 * (self.depth_edges[1:] + self.depth_edges[:-1])


def segment_edges(unit, segments):
    """Segment edges with l0 an edge; each zone gets segments in proportion to its length."""
    l0, l = unit.l0, unit.length
    if l - l0 <= 1e-12 * l:
        return np.linspace(0.0, l, segments + 1)
    n0 = min(max(1, int(round(segments * l0 / l))), segments - 1)
    return np.concatenate([np.linspace(0.0, l0, n0 + 1), np.linspace(l0, l, segments - n0 + 1)[1:]])


def _ring_influence(unit, edges, radius, y, correction, order=8):
    """Matrix (len(y), N): settlement at y per unit friction (Pa) on each segment."""
    x, w = np.polynomial.legendre.leggauss(order)
    out = np.zeros((len(y), len(edges) - 1))
    for j in range(len(edges) - 1):
        a, b, rho = edges[j], edges[j + 1], radius[j]
        for i, yi in enumerate(y):
            pieces = [(a, yi), (yi, b)] if a < yi < b else [(a, b)]
            total = 0.0
            for lo, hi in pieces:
                s = 0.5 * (hi - lo) * x + 0.5 * (hi + lo)
                ds = 0.5 * (hi - lo) * w
                total += np.sum(friction_ring_settlement(1.0, rho, ds, yi - s, unit.soil_modulus,
                                                         unit.soil_poisson, correction))
            out[i, j] = total
    return out


def solve_compatibility(unit, segments=200):
    """Solve w11 = w12 (Eq 27) with equilibrium; returns a :class:`NumericSolution`."""
    if segments < 4:
        raise ValueError("segments must be >= 4, got %r" % segments)
    edges = segment_edges(unit, segments)
    n = len(edges) - 1
    ds = np.diff(edges)
    mids = 0.5 * (edges[1:] + edges[:-1])
    radius = np.where(mids < unit.l0, unit.equivalent_radius, unit.radius)
    E_s, mu_s, P, l = unit.soil_modulus, unit.soil_poisson, unit.pile_top_force, unit.length
    ring_force = 2.0 * math.pi * radius * ds           # N per Pa of friction on each segment
    area = math.pi * radius ** 2

    # soil side, Eq 17 (unknowns x = [tau_1..tau_N, P_R])
    soil = np.zeros((n, n + 1))
    soil[:, :n] = _ring_influence(unit, edges, radius, mids, unit.beta_R)
    soil[:, n] = base_reaction_settlement(1.0, unit.radius, l - mids, E_s, mu_s, unit.beta_R)
    soil_rhs = soil_load_settlement(unit.soil_pressure, unit.plate_half_width, mids, E_s, mu_s, unit.beta_R)

    # column side, Eq 22: base settlement (same for every row) ...
    base_row = np.zeros(n + 1)
    base_row[:n] = _ring_influence(unit, edges, radius, np.array([l]), unit.xi_R)[0]
    base_row[n] = base_reaction_settlement(1.0, unit.radius, 0.0, E_s, mu_s, unit.xi_R)
    base_const = float(soil_load_settlement(unit.soil_pressure, unit.plate_half_width, l, E_s, mu_s, unit.xi_R))
    # ... plus the compression (Eq 21) from y_i down to the base. The axial force at the top
    # of segment k is P - sum_{j<k} ring_force_j tau_j; within a segment it falls linearly.
    k_poisson = 2.0 * unit.column_poisson / math.tan(unit.column_friction_angle)
    E_a = unit.column_modulus
    comp = np.zeros((n, n + 1))
    comp_const = np.zeros(n)
    for i in range(n):
        for k in range(i, n):
            length = ds[k] if k > i else 0.5 * ds[k]
            start = edges[k] if k > i else mids[k]
            drop_to_start = ring_force[k] / ds[k] * (start - edges[k])    # force lost above 'start' in seg k
            # integral over [start, edges[k+1]] of N(s) ds / (area E_a):
            # N(s) = N_top_k - ring_force_k/ds_k * (s - edge_k) tau_k
            coef_k = -(drop_to_start * length + 0.5 * ring_force[k] / ds[k] * length ** 2)
            comp[i, :k] += -ring_force[:k] * length / (area[k] * E_a)
            comp[i, k] += coef_k / (area[k] * E_a) - k_poisson * length / E_a
            comp_const[i] += P * length / (area[k] * E_a)
    column = comp + base_row[None, :]
    column_rhs = comp_const + base_const

    system = np.zeros((n + 1, n + 1))
    rhs = np.zeros(n + 1)
    system[:n] = soil - column
    rhs[:n] = column_rhs - soil_rhs
    system[n, :n] = ring_force
    system[n, n] = 1.0
    rhs[n] = P
    x = np.linalg.solve(system, rhs)
    tau, p_base = x[:n], float(x[n])

    axial = P - np.concatenate([[0.0], np.cumsum(ring_force * tau)])
    # head settlement: column side at y = 0 (full compression) and soil side at y = 0
    full = np.zeros(n + 1)
    full_const = 0.0
    for k in range(n):
        full[:k] += -ring_force[:k] * ds[k] / (area[k] * E_a)
        full[k] += -0.5 * ring_force[k] * ds[k] / (area[k] * E_a) - k_poisson * ds[k] / E_a
        full_const += P * ds[k] / (area[k] * E_a)
    w12_head = float((full + base_row) @ x) + full_const + base_const
    soil_head = _ring_influence(unit, edges, radius, np.array([0.0]), unit.beta_R)[0] @ tau
    soil_head += float(base_reaction_settlement(p_base, unit.radius, l, E_s, mu_s, unit.beta_R))
    soil_head += float(soil_load_settlement(unit.soil_pressure, unit.plate_half_width, 0.0, E_s, mu_s, unit.beta_R))
    return NumericSolution(depth_edges=edges, radius=radius, friction=tau, base_force=p_base,
                           head_settlement=w12_head, soil_head_settlement=float(soil_head), axial_force=axial)
