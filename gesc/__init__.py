"""Code shared by the YADE scripts and the analysis: config loading, unit conversion.

Runs on Debian's Python (numpy 1.24) and in the venv (numpy 2.x); standard library,
PyYAML and jsonschema only.
"""
