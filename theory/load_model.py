"""From the plate force to the column head load P and the soil load P_s (Eq 51).

The DEM is plane: a strip plate of width D and out-of-plane thickness t on a row of columns
(walls of width 2r at spacing s). The theory is axisymmetric: one column of radius r in its
unit cell. The two are tied together by stresses, not forces:

- plate pressure q = F / (D t), t the DEM's out-of-plane thickness (default 1 m, PFC2D's unit
  thickness; t = pi D / 4 would give the pressure of a circular plate of diameter D);
- replacement ratio of the plane model a = 2 r / s (the area ratio of a row of walls); the
  axisymmetric unit cell is given the same a;
- Eq 51 prints n = P / P_s with loads; read as the stress ratio n = sigma_c / sigma_s (what
  Table 2 reports and the DEM measures). Vertical equilibrium of the cell,
  q = a sigma_c + (1 - a) sigma_s, then gives sigma_s = q / (1 + a (n - 1)), sigma_c = n sigma_s;
- load model 'plate_pressure' (default): P = pi r^2 sigma_c and P_s = sigma_s (a pressure,
  as Eq 14 needs).
- load model 'plate_force': the plane model's force on one column, F a n / (1 + a(n-1)) / N_c,
  is taken as P directly (no 2D-to-axisymmetric mapping); P_s = sigma_s as above. It puts
  the force of a 2D wall of thickness t on a 3D column and so overloads it by t/(pi r / 2)
  against 'plate_pressure'; it is there to show how much the mapping matters.

Plate shape (switch ``plate_shape`` of theory/readings.py):
- 'strip' (reading ``consistent``): the plane model's strip, q = F / (D t), a = 2 r / s;
- 'disc' (reading ``as_printed``): the axisymmetric theory's own geometry, a circular plate of
  diameter D carrying the N_c columns under it: q = 4 F / (pi D^2), a = N_c r^2 / (D/2)^2.
  The paper states neither; the disc is what an axisymmetric reader of §3 assumes.
"""
import math


def plate_pressure(plate_force, plate_width, out_of_plane_thickness):
    """q = F / (D t) (Pa): mean pressure under the plane model's plate."""
    if plate_width <= 0 or out_of_plane_thickness <= 0:
        raise ValueError("plate_width and out_of_plane_thickness must be > 0 m")
    return plate_force / (plate_width * out_of_plane_thickness)


def replacement_ratio(column_radius, column_spacing):
    """a = 2 r / s (-): area replacement ratio of a row of columns of width 2r at spacing s."""
    if not 0 < 2 * column_radius < column_spacing:
        raise ValueError("need 0 < 2 r < s; got r = %r m, s = %r m" % (column_radius, column_spacing))
    return 2.0 * column_radius / column_spacing


def stress_split(pressure, replacement, stress_ratio):
    """(sigma_c, sigma_s) in Pa from q, a and n = sigma_c / sigma_s (Eq 51 as a stress ratio)."""
    if stress_ratio <= 0:
        raise ValueError("stress_ratio n must be > 0, got %r" % stress_ratio)
    if not 0 <= replacement < 1:
        raise ValueError("replacement ratio a must be in [0, 1), got %r" % replacement)
    sigma_s = pressure / (1.0 + replacement * (stress_ratio - 1.0))
    return stress_ratio * sigma_s, sigma_s


def disc_plate_pressure(plate_force, plate_width):
    """q = 4 F / (pi D^2) (Pa): the plate force on a circular plate of diameter D."""
    if plate_width <= 0:
        raise ValueError("plate_width must be > 0 m")
    return 4.0 * plate_force / (math.pi * plate_width ** 2)


def disc_replacement_ratio(column_radius, columns_under_plate, plate_width):
    """a = N_c r^2 / (D/2)^2 (-): N_c columns of radius r under a circular plate of diameter D."""
    a = columns_under_plate * column_radius ** 2 / (plate_width / 2.0) ** 2
    if not 0 < a < 1:
        raise ValueError("need 0 < N_c r^2 / (D/2)^2 < 1; got N_c = %r, r = %r m, D = %r m"
                         % (columns_under_plate, column_radius, plate_width))
    return a


def column_and_soil_load(plate_force, stress_ratio, column_radius, column_spacing, columns_under_plate,
                         plate_width, out_of_plane_thickness, model="plate_pressure", plate_shape="strip"):
    """(P in N, P_s in Pa, q in Pa, a) for one column of the row under the plate."""
    if plate_shape == "strip":
        q = plate_pressure(plate_force, plate_width, out_of_plane_thickness)
        a = replacement_ratio(column_radius, column_spacing)
    elif plate_shape == "disc":
        q = disc_plate_pressure(plate_force, plate_width)
        a = disc_replacement_ratio(column_radius, columns_under_plate, plate_width)
    else:
        raise ValueError("plate_shape must be 'strip' or 'disc', got %r" % plate_shape)
    sigma_c, sigma_s = stress_split(q, a, stress_ratio)
    if model == "plate_pressure":
        head = math.pi * column_radius ** 2 * sigma_c
    elif model == "plate_force":
        head = plate_force * a * stress_ratio / (1.0 + a * (stress_ratio - 1.0)) / columns_under_plate
    else:
        raise ValueError("load model must be 'plate_pressure' or 'plate_force', got %r" % model)
    return head, sigma_s, q, a
