"""The elastic twin's model: its geometry, mesh and linear solve (SI: m, Pa, N).

The box, plate, cushion and columns of one case as a plane-strain linear-elastic continuum
(:class:`TwinModel`, made from the config by :func:`twin_model`), meshed with Q1 quadrilaterals on a
tensor-product grid whose lines fall on every material boundary (:func:`twin_mesh`), and solved at unit
plate settlement (:func:`solve_unit_settlement`, :func:`solve_unit_field`). What the twin is for and
how n is read: :mod:`continuum.elastic_twin`.
"""
import math
import time
from dataclasses import dataclass

import numpy as np
from skfem import Basis, BilinearForm, ElementQuad1, ElementVector, Functional, MeshQuad, asm, condense, solve
from skfem.helpers import ddot, sym_grad, trace

from continuum.materials import continuum_moduli, lame_parameters_plane_strain
from gesc.units import m_to_mm, mm_to_m

# ----------------------------------------------------------------------------- geometry
@dataclass(frozen=True)
class TwinModel:
    """The elastic twin of one case, SI (m, Pa).

    column_radius is None for the control (no column); footprint_centres and
    footprint_half_width are where n is read (see :func:`stress_footprints`); surface_layers,
    ((depth, factor), ...) in m, from the surface down: the ground above each depth (and below
    the one before) has the sand's modulus times its factor (:func:`surface_layer_factors`).
    """
    width: float
    height: float
    plate_width: float
    cushion_thickness: float
    thickness: float
    sand_modulus: float
    sand_poisson: float
    aggregate_modulus: float
    aggregate_poisson: float
    column_centres: tuple
    column_radius: float = None
    column_length: float = None
    footprint_centres: tuple = ()
    footprint_half_width: float = None
    stress_band: float = None
    surface_layers: tuple = ()

    @property
    def plate_centre(self):
        """x of the plate's centre (m): the plate is centred on the top."""
        return 0.5 * self.width

    @property
    def column_head(self):
        """y of the column heads (m): the cushion's base, H - l1."""
        return self.height - self.cushion_thickness


def column_centres(cfg):
    """x (m) of every column centre: a row of `columns.count_under_plate` centred under the plate.

    Re-derived from yade_scripts/column.py (`column_centres`), which the venv cannot import:
    x_k = W/2 + (k - (N-1)/2) s, k = 0..N-1, s = `columns.spacing_mm`.
    """
    n = cfg["columns"]["count_under_plate"]
    s = mm_to_m(cfg["columns"]["spacing_mm"])
    xm = 0.5 * mm_to_m(cfg["model"]["width_mm"])
    return tuple(xm + (k - 0.5 * (n - 1)) * s for k in range(n))


def reference_radius(cfg):
    """The largest column radius of the study (m), 0 without columns: case A's footprint radius.

    As yade_scripts/scene.py (`reference_radius`): the control reads the widest column's footprints.
    """
    radii = [c["column_radius_mm"] for c in cfg["cases"].values() if c["column_radius_mm"] is not None]
    return mm_to_m(max(radii)) if radii else 0.0


FOOTPRINTS = ("dem", "column")


def stress_footprints(cfg, case, footprint="dem"):
    """(centres, half-width) in m of the column footprints over which n's column stress is read.

    footprint "dem" (the default, what the table holds): the DEM's footprints
    (yade_scripts/loading.py `stress_geometry`, yade_scripts/recorders.py `head_stresses`):
    the encased column |x - x_c| <= r + 2 r_g, with r_g the encasement disc radius of the scale
    (`packing.encasement_radius_mm`), at the column centres; the soil is the rest of the width
    under the plate (outside the outer columns too, up to the plate's edges); both in the band of
    `dem.stress_band_mm` below the column heads y = H - l1, averaged over the band's area (the
    DEM's Love-Weber average is a volume average). The FE column itself is 2r wide (no
    encasement): its footprint holds a strip 2 r_g wide of sand on each side, where the DEM's
    holds the chain of encasement discs.
    footprint "column": the bare column |x - x_c| <= r (the theory's replacement ratio a = 2r/s).
    The control case A reads the same footprints as the widest column's cases (r = the study's
    largest radius), in plain sand, either way.
    """
    if footprint not in FOOTPRINTS:
        raise ValueError("footprint = %r: must be one of %s" % (footprint, FOOTPRINTS))
    r = case["column_radius_mm"]
    radius = mm_to_m(r) if r is not None else reference_radius(cfg)
    if radius == 0.0:
        return (), None
    if footprint == "column":
        return column_centres(cfg), radius
    return column_centres(cfg), radius + 2.0 * mm_to_m(cfg["packing"]["encasement_radius_mm"])


def twin_model(cfg, case_name, footprint="dem", moduli="biaxial", surface_layers=()):
    """The :class:`TwinModel` of case ``case_name`` of an effective config (gesc.config.load_config).

    footprint: where n is read, "dem" or "column" (:func:`stress_footprints`); moduli: how the
    config's E and nu become the continuum's (:func:`continuum_moduli`); surface_layers:
    ((depth_mm, factor), ...), softer layers under the surface (:class:`TwinModel`).
    """
    m, pl = cfg["model"], cfg["plate"]
    (Es, nus), (Ea, nua) = (continuum_moduli(cfg["materials"][k], moduli) for k in ("sand", "aggregate"))
    case = cfg["cases"][case_name]
    centres, half = stress_footprints(cfg, case, footprint)
    has_column = case["column_radius_mm"] is not None
    return TwinModel(
        width=mm_to_m(m["width_mm"]), height=mm_to_m(m["height_mm"]), plate_width=mm_to_m(pl["width_mm"]),
        cushion_thickness=mm_to_m(m["cushion_thickness_mm"]), thickness=mm_to_m(m["out_of_plane_thickness_mm"]),
        sand_modulus=Es, sand_poisson=nus, aggregate_modulus=Ea, aggregate_poisson=nua,
        column_centres=column_centres(cfg) if has_column else (),
        column_radius=mm_to_m(case["column_radius_mm"]) if has_column else None,
        column_length=mm_to_m(case["column_length_mm"]) if has_column else None,
        footprint_centres=centres, footprint_half_width=half,
        stress_band=mm_to_m(cfg["dem"]["stress_band_mm"]),
        surface_layers=check_surface_layers([(mm_to_m(d), f) for d, f in surface_layers], mm_to_m(m["height_mm"])))


# ----------------------------------------------------------------------------- mesh
def graded_lines(breaks, element_size):
    """Mesh-line coordinates (m) through every break, each interval cut into equal parts of at most h.

    breaks: the coordinates that must be mesh lines (material boundaries, plate edges, band and
    footprint edges), any order, duplicates within 1 nm merged; element_size h in m.
    """
    if not element_size > 0:
        raise ValueError("element size h = %r m: must be positive" % element_size)
    b = np.unique(np.round(np.asarray(breaks, dtype=float), 9))
    lines = [b[:1]]
    for lo, hi in zip(b[:-1], b[1:], strict=True):
        k = max(1, int(math.ceil((hi - lo) / element_size - 1e-9)))
        lines.append(np.linspace(lo, hi, k + 1)[1:])
    return np.concatenate(lines)


def mesh_breaks(model):
    """(x breaks, y breaks) in m: every line the mesh must hold for ``model``."""
    xs = [0.0, model.width, model.plate_centre - 0.5 * model.plate_width, model.plate_centre + 0.5 * model.plate_width]
    ys = [0.0, model.height, model.column_head]
    for xc in model.column_centres:
        xs += [xc - model.column_radius, xc + model.column_radius]
    if model.column_radius is not None:
        ys.append(model.column_head - model.column_length)
    for xc in model.footprint_centres:
        xs += [xc - model.footprint_half_width, xc + model.footprint_half_width]
    if model.stress_band:
        ys.append(model.column_head - model.stress_band)
    ys += [model.height - depth for depth, _ in model.surface_layers]
    return xs, ys


def twin_mesh(model, element_size):
    """The tensor-product Q1 mesh of ``model`` (skfem.MeshQuad) at element size h (m)."""
    xs, ys = mesh_breaks(model)
    return MeshQuad.init_tensor(graded_lines(xs, element_size), graded_lines(ys, element_size))


def element_centroids(mesh):
    """(x, y) of every element's centroid (m), arrays of the element count."""
    c = mesh.p[:, mesh.t].mean(axis=1)
    return c[0], c[1]


def column_elements(mesh, model):
    """Boolean mask of the elements inside a column (aggregate)."""
    x, y = element_centroids(mesh)
    inside = np.zeros(mesh.t.shape[1], dtype=bool)
    if model.column_radius is None:
        return inside
    in_depth = (y < model.column_head) & (y > model.column_head - model.column_length)
    for xc in model.column_centres:
        inside |= in_depth & (np.abs(x - xc) < model.column_radius)
    return inside


def check_surface_layers(layers, height):
    """((depth m, factor), ...) sorted, or a ValueError: depths in (0, height) m, distinct; factors > 0."""
    layers = tuple(sorted((float(d), float(f)) for d, f in layers))
    depths = [d for d, _ in layers]
    bad = [(d, f) for d, f in layers if not (0 < d < height and f > 0)]
    if bad or len(set(depths)) != len(depths):
        raise ValueError("surface layers %s (depth m, factor): each depth must lie in (0, %g) m and be given"
                         " once, each factor be > 0" % (list(layers), height))
    return layers


def surface_layer_factors(model, y):
    """The factor on the sand's modulus of the elements at heights y (m); NaN outside every surface layer.

    A layer of ``model.surface_layers`` spans from the depth of the one above it (the surface for
    the first) to its own depth; its elements, sand or aggregate, take E_s times its factor and
    nu_s. What it stands for: the grains under the plate are softer in place than the body of the
    ground (validation/strain_profile.py measures it), a layer the continuum otherwise lacks.
    """
    depth = model.height - np.asarray(y, dtype=float)
    factor = np.full(depth.shape, np.nan)
    top = 0.0
    for bottom, f in check_surface_layers(model.surface_layers, model.height):
        factor[(depth > top) & (depth < bottom)] = f
        top = bottom
    return factor


# ----------------------------------------------------------------------------- the solve
@BilinearForm
def _elasticity(u, v, w):
    # sigma(u) : eps(v) with element-wise Lamé constants w.lam, w.mu (Pa)
    eps_u, eps_v = sym_grad(u), sym_grad(v)
    return w.lam * trace(eps_u) * trace(eps_v) + 2.0 * w.mu * ddot(eps_u, eps_v)


# the in-plane stresses (Pa, tension positive) of the displacement field w.u, with element-wise
# Lamé constants w.lam, w.mu (plane strain); element means by .elemental (analysis/yield_zone.py too)
@Functional
def stress_xx(w):
    eps = sym_grad(w.u)
    return w.lam * trace(eps) + 2.0 * w.mu * eps[0, 0]


@Functional
def stress_yy(w):
    eps = sym_grad(w.u)
    return w.lam * trace(eps) + 2.0 * w.mu * eps[1, 1]


@Functional
def stress_xy(w):
    return 2.0 * w.mu * sym_grad(w.u)[0, 1]


@Functional
def element_area(w):
    return 1.0 + 0.0 * w.x[0]


@dataclass(frozen=True)
class TwinSolution:
    """A solve at unit settlement, SI: the plate's force per thickness and unit w (Pa), the band stresses.

    sigma_column, sigma_soil: mean sigma_yy (Pa, tension positive) in the band over the column
    footprints and over the rest of the plate width, per unit settlement (NaN where not read).
    """
    force_per_unit_settlement: float
    sigma_column: float
    sigma_soil: float
    elements: int
    dofs: int
    seconds: float


@dataclass(frozen=True)
class TwinField:
    """The twin solved at plate settlement w = 1 m, SI: what the stresses are computed from.

    mesh (skfem.MeshQuad), basis (vector Q1), u the nodal displacements (m, per m of w),
    lam and mu the Lamé constants (Pa) per element and quadrature point, column the aggregate
    elements' mask, force_per_unit_settlement the plate's force per thickness and unit w (Pa).
    """
    mesh: object
    basis: object
    u: np.ndarray
    lam: np.ndarray
    mu: np.ndarray
    column: np.ndarray
    force_per_unit_settlement: float
    seconds: float


def solve_unit_field(model, element_size):
    """Solve the twin at plate settlement w = 1 m (linear: any w is a multiple of it): a :class:`TwinField`.

    The plate's force is the sum of the vertical nodal reactions (K u) of the plate's degrees of
    freedom, edge nodes included.
    """
    t0 = time.perf_counter()
    mesh = twin_mesh(model, element_size)
    basis = Basis(mesh, ElementVector(ElementQuad1()))
    column = column_elements(mesh, model)
    lam_s, mu_s = lame_parameters_plane_strain(model.sand_modulus, model.sand_poisson)
    lam_a, mu_a = lame_parameters_plane_strain(model.aggregate_modulus, model.aggregate_poisson)
    nqp = basis.X.shape[1]
    lam_e, mu_e = np.where(column, lam_a, lam_s), np.where(column, mu_a, mu_s)
    factor = surface_layer_factors(model, element_centroids(mesh)[1])
    layered = ~np.isnan(factor)
    lam_e = np.where(layered, factor * lam_s, lam_e)
    mu_e = np.where(layered, factor * mu_s, mu_e)
    lam = np.repeat(lam_e[:, None], nqp, axis=1)
    mu = np.repeat(mu_e[:, None], nqp, axis=1)
    K = asm(_elasticity, basis, lam=lam, mu=mu)

    x, y = mesh.p
    tol = 1e-9
    half = 0.5 * model.plate_width
    walls = np.flatnonzero((np.abs(x) < tol) | (np.abs(x - model.width) < tol))
    base = np.flatnonzero(np.abs(y) < tol)
    plate = np.flatnonzero((np.abs(y - model.height) < tol) & (np.abs(x - model.plate_centre) <= half + tol))
    dofs_x, dofs_y = basis.nodal_dofs[0], basis.nodal_dofs[1]
    fixed = np.unique(np.concatenate([dofs_x[walls], dofs_x[base], dofs_y[base], dofs_x[plate], dofs_y[plate]]))
    u = np.zeros(basis.N)
    u[dofs_y[plate]] = -1.0
    u = solve(*condense(K, np.zeros(basis.N), x=u, D=fixed))
    force = -float((K @ u)[dofs_y[plate]].sum())      # the plate pushes down: reaction upward on it
    return TwinField(mesh, basis, u, lam, mu, column, force, time.perf_counter() - t0)


def solve_unit_settlement(model, element_size):
    """Solve the twin at plate settlement w = 1 m (linear: any w is a multiple of it).

    Returns a :class:`TwinSolution` (:func:`solve_unit_field`, then the band stresses).
    """
    t0 = time.perf_counter()
    field = solve_unit_field(model, element_size)
    mesh, basis, u, lam, mu = field.mesh, field.basis, field.u, field.lam, field.mu
    half = 0.5 * model.plate_width
    sigma_c = sigma_s = float("nan")
    if model.footprint_centres:
        ub = basis.interpolate(u)
        syy = stress_yy.elemental(basis, u=ub, lam=lam, mu=mu)
        area = element_area.elemental(basis)
        xe, ye = element_centroids(mesh)
        band = (ye < model.column_head) & (ye > model.column_head - model.stress_band)
        under_plate = np.abs(xe - model.plate_centre) < half
        in_footprint = np.zeros_like(band)
        for xc in model.footprint_centres:
            in_footprint |= np.abs(xe - xc) < model.footprint_half_width
        col, soil = band & in_footprint & under_plate, band & ~in_footprint & under_plate
        sigma_c = float(syy[col].sum() / area[col].sum())
        sigma_s = float(syy[soil].sum() / area[soil].sum())
    return TwinSolution(field.force_per_unit_settlement, sigma_c, sigma_s, mesh.t.shape[1], basis.N,
                        time.perf_counter() - t0)


def strip_stress_ratios(model, layers_mm, column_x_mm, soil_x_mm, element_size):
    """[(top_mm, bottom_mm, n)]: the mean sigma_yy over x in ``column_x_mm`` against that over
    ``soil_x_mm`` (mm), element by element (centroids), in each layer between consecutive depths
    (mm below the surface) of ``layers_mm``: n layer by layer, as validation/strain_profile.py reads
    the DEM's increments in the same strips (the twin has no self-weight)."""
    field = solve_unit_field(model, element_size)
    syy = stress_yy.elemental(field.basis, u=field.basis.interpolate(field.u), lam=field.lam, mu=field.mu)
    area = element_area.elemental(field.basis)
    xe, ye = (m_to_mm(c) for c in element_centroids(field.mesh))
    depth = m_to_mm(model.height) - ye
    depths = sorted(float(z) for z in layers_mm)
    out = []
    for top, bottom in zip(depths[:-1], depths[1:], strict=True):
        layer = (depth > top) & (depth < bottom)
        col = layer & (xe > column_x_mm[0]) & (xe < column_x_mm[1])
        soil = layer & (xe > soil_x_mm[0]) & (xe < soil_x_mm[1])
        if not (col.any() and soil.any()):
            raise ValueError("strip profile %g-%g mm: no element in a strip (column %s, soil %s mm)"
                             % (top, bottom, column_x_mm, soil_x_mm))
        sc = syy[col].sum() / area[col].sum()        # .elemental gives each element's integral
        ss = syy[soil].sum() / area[soil].sum()
        out.append((top, bottom, float(sc / ss)))
    return out
