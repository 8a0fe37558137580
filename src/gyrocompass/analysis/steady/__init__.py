"""The steady position of the spin axis and the small oscillations about it: the
equilibrium of the full equations, their eigenvalues there, and the linearisation both use."""
