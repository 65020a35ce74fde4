"""Slow NumPy twins of the kernels, written from the documented conventions and formulas,
not from the kernels: raster (clip, set-up, coverage), vertex (transforms), lighting (the
illumination equation), shading (the four shading models per pixel), framebuffer (GL's
depth test and colour writes)."""
