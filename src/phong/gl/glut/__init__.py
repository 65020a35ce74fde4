"""GLUT's solid shapes, with freeglut's geometry."""
