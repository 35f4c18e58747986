"""The plane-strain continuum models of the study's box: the elastic twin (a linear-elastic
finite-element model of the same box, plate, cushion and columns) and the yield zone of its stresses.

- :mod:`continuum.materials`: plane-strain elasticity, the oedometric modulus, n;
- :mod:`continuum.twin`: the twin's geometry, mesh and solve;
- :mod:`continuum.elastic_twin`: the twin of every case of the study (``python -m continuum.elastic_twin``);
- :mod:`continuum.strength`: the geostatic state and the Mohr-Coulomb strength of a cohesionless ground;
- :mod:`continuum.yield_zone`: where the twin's stresses exceed that strength (``python -m continuum.yield_zone``).
"""
