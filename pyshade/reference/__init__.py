"""The NumPy twin of pyshade's GLSL, in float64, vectorised over points."""
