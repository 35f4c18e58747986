"""The unit cell of the row of columns: one column in a cell of the spacing's width, smooth walls.

Balaam & Booker's (1981) reference problem in the plane model: the row of columns under the
plate is a repetition of cells of the spacing s (D/3), and by symmetry each cell's sides are
smooth, laterally fixed planes. The cell is the study's model cut to one column: the box is s
wide (the same height, cushion, underlying layer, gradation and area density: the particle count
scaled by s/W), its side walls frictionless (``model.side_wall_friction_deg: 0``), one column at
its centre, and a plate as wide as the cell less the smallest sand radius (so that no grain fits
beside it) at the study's plate pressure (force and mass scaled by the width). Everything else
(materials, micro-parameters, the DEM settings, the cases) is the study's.

With ``--geometry balaam_booker`` the cell is Balaam & Booker's own: no cushion (the plate on the
column heads and the ground) and every column on the base (its length the box's height), so that
one vertical strain holds down the whole column.

``python -m gesc.unit_cell --config config.yaml --scale quick --out DIR/config.yaml`` writes the
cell's config; the study's own entry scripts then run on it (``make unit-cell``), and
``python -m validation.unit_cell`` compares the cell's single loadings with
:func:`theory.design_methods.balaam_booker_plane_cell`.
"""
import argparse
import copy
import os

import yaml

from gesc.config import exit_on_config_error, load_config, validate_config


GEOMETRIES = ("study", "balaam_booker")


def unit_cell_config(eff, geometry="study"):
    """The raw config (file layout, one scale of the same name, no override) of the unit cell of the
    effective config ``eff`` (:func:`gesc.config.load_config`). mm, N, kg as the config.

    ``geometry``: ``study``, the study's section cut to one spacing (its cushion, its column
    lengths); ``balaam_booker``, their cell (no cushion, no layer below: every column from the base
    to the plate)."""
    if geometry not in GEOMETRIES:
        raise ValueError("unit cell geometry %r: must be one of %s" % (geometry, ", ".join(GEOMETRIES)))
    cell = copy.deepcopy({k: v for k, v in eff.items() if k != "scale"})
    m, pl, p, col = cell["model"], cell["plate"], cell["packing"], cell["columns"]
    s, W, D = col["spacing_mm"], m["width_mm"], pl["width_mm"]
    m["width_mm"] = s
    m["side_wall_friction_deg"] = 0.0
    pl["width_mm"] = s - p["sand_radius_min_mm"]
    width_ratio = pl["width_mm"] / D
    cell["load"]["peak_load_N"] = eff["load"]["peak_load_N"] * width_ratio
    pl["mass_kg"] = eff["plate"]["mass_kg"] * width_ratio
    p["particle_count"] = int(round(p["particle_count"] * s / W))
    col["count_under_plate"] = 1
    if geometry == "balaam_booker":
        m["cushion_thickness_mm"] = 0.0
        m["underlying_layer_thickness_mm"] = 0.0
        for case in cell["cases"].values():
            if case.get("column_length_mm") is not None:
                case["column_length_mm"] = m["height_mm"]
    cell["scale"] = eff["scale"]
    cell["scales"] = {eff["scale"]: {}}
    return cell


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m gesc.unit_cell", description=__doc__.split("\n")[0])
    ap.add_argument("--config", default=None, help="the study's config (default config.yaml)")
    ap.add_argument("--scale", default=None, help="its scale (default the config's)")
    ap.add_argument("--geometry", choices=GEOMETRIES, default="study",
                    help="study: the study's section cut to one spacing (default); balaam_booker: no cushion,"
                         " every column on the base")
    ap.add_argument("--out", required=True, help="the unit cell's config file to write")
    a = ap.parse_args(argv)
    cell = unit_cell_config(load_config(a.config, a.scale), a.geometry)
    validate_config(cell)
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    with open(a.out + ".tmp", "w") as fh:
        fh.write("# the unit cell (%s geometry) of %s at the %s scale (python -m gesc.unit_cell)\n"
                 % (a.geometry, a.config or "config.yaml", cell["scale"]))
        yaml.safe_dump(cell, fh, sort_keys=False)
    os.replace(a.out + ".tmp", a.out)
    print("unit cell: %g mm wide, plate %g mm and %g N, %d discs, one column; %s"
          % (cell["model"]["width_mm"], cell["plate"]["width_mm"], cell["load"]["peak_load_N"],
             cell["packing"]["particle_count"], a.out))


if __name__ == "__main__":
    exit_on_config_error(main)
