"""The validation diagnostics: the checks of the model against its references, each a command
(docs/validation/ says what each found): the unit cell against Balaam & Booker, the extrapolation
to 1500 cycles against runs of all 1500, the resolutions, the cases' cycles side by side, the
search of the model time per cycle, the loadings compared, the held load, the zero-load drift, the
strain profile along a column and the samples in an oedometer. The study's own post-processing is
in analysis/.
"""
