"""The OpenGL 1.x commands, by topic, with PyOpenGL's names and signatures."""
