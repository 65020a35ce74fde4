"""Materials on GLUT teapots: a classic PyOpenGL + GLUT program, unmodified.

    python teapots.py                       # needs a display and OpenGL (PyOpenGL + freeglut)
    phong run teapots.py -o teapots.png     # headless: phong.gl serves OpenGL.GL/GLU/GLUT

Six teapots in a 3 x 2 grid, one material each (ambient, diffuse, specular, shininess, as
glMaterialfv sets them), lit by one positional light with a local viewer. Keys: w toggles
wireframe (glPolygonMode), Esc quits.
"""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

MATERIALS = [  # ambient, diffuse, specular, shininess
    ((0.25, 0.20, 0.07), (0.75, 0.61, 0.23), (0.63, 0.56, 0.37), 51.2),   # gold
    ((0.19, 0.07, 0.02), (0.70, 0.27, 0.08), (0.26, 0.14, 0.09), 12.8),   # copper
    ((0.02, 0.17, 0.02), (0.08, 0.61, 0.08), (0.63, 0.73, 0.63), 76.8),   # emerald
    ((0.17, 0.01, 0.01), (0.61, 0.04, 0.04), (0.73, 0.63, 0.63), 76.8),   # ruby
    ((0.10, 0.19, 0.17), (0.40, 0.74, 0.69), (0.30, 0.31, 0.31), 12.8),   # turquoise
    ((0.19, 0.19, 0.19), (0.51, 0.51, 0.51), (0.51, 0.51, 0.51), 51.2),   # silver
]
wire = False


def init():
    glClearColor(0.1, 0.1, 0.15, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_NORMALIZE)
    glLightfv(GL_LIGHT0, GL_POSITION, (2.0, 4.0, 6.0, 1.0))
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.4, 0.4, 0.4, 1.0))
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE if wire else GL_FILL)
    for i, (ambient, diffuse, specular, shininess) in enumerate(MATERIALS):
        glPushMatrix()
        glTranslatef(-2.6 + 2.6 * (i % 3), 1.2 - 2.4 * (i // 3), 0.0)
        glRotatef(20.0, 1.0, 0.0, 0.0)
        glMaterialfv(GL_FRONT, GL_AMBIENT, (*ambient, 1.0))
        glMaterialfv(GL_FRONT, GL_DIFFUSE, (*diffuse, 1.0))
        glMaterialfv(GL_FRONT, GL_SPECULAR, (*specular, 1.0))
        glMaterialf(GL_FRONT, GL_SHININESS, shininess)
        glutSolidTeapot(0.8)
        glPopMatrix()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, w / max(h, 1), 1.0, 30.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.0, 0.0, 9.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)


def keyboard(key, x, y):
    global wire
    if key == b"\x1b":
        sys.exit(0)
    if key == b"w":
        wire = not wire
        glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(640, 420)
glutCreateWindow(b"teapots")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
