"""Compiled kernels (numba), one module per pipeline stage; the public API lives outside."""
