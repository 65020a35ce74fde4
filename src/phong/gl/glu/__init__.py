"""GLU: quadrics, view matrices, error strings, with libGLU's geometry."""
