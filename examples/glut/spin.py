"""A spinning torus under a moving spot light: an animated PyOpenGL + GLUT program.

    phong run spin.py --frames 60 -o spin.gif        # 2 s of animation at 30 frames/s
    phong run spin.py --keys "s f" --frames 3 -o spin_%d.png

The torus turns by glutGet(GLUT_ELAPSED_TIME) (under `phong run`, a virtual clock: the same
frames on every run), redrawn from a glutTimerFunc every 33 ms. The spot light circles it,
shown as a small wire sphere; glShadeModel toggles with s (smooth) and f (flat), and the
torus's outline is drawn over it with GL_LINE polygons pulled forward by glPolygonOffset.
"""

import math
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *


def init():
    glClearColor(0.0, 0.0, 0.0, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (1.0, 0.9, 0.7, 1.0))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.25, 0.25, 0.3, 1.0))
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45.0)
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 8.0)
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.01)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.3, 0.5, 0.9, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0)


def display():
    t = glutGet(GLUT_ELAPSED_TIME) / 1000.0
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 2.0, 7.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    light = (2.6 * math.cos(t), 2.2, 2.6 * math.sin(t) + 1.0, 1.0)
    glLightfv(GL_LIGHT0, GL_POSITION, light)
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, tuple(-c for c in light[:3]))
    glPushMatrix()
    glTranslatef(*light[:3])
    glDisable(GL_LIGHTING)
    glColor3f(1.0, 0.9, 0.5)
    glutWireSphere(0.15, 8, 6)
    glEnable(GL_LIGHTING)
    glPopMatrix()
    glPushMatrix()
    glRotatef(40.0 * t, 0.0, 1.0, 0.0)
    glRotatef(60.0, 1.0, 0.0, 0.0)
    glEnable(GL_POLYGON_OFFSET_FILL)
    glPolygonOffset(1.0, 1.0)
    glutSolidTorus(0.45, 1.4, 16, 32)
    glDisable(GL_POLYGON_OFFSET_FILL)
    glDisable(GL_LIGHTING)
    glColor3f(0.1, 0.1, 0.2)
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    glutSolidTorus(0.45, 1.4, 16, 32)
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)
    glEnable(GL_LIGHTING)
    glPopMatrix()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / max(h, 1), 1.0, 50.0)
    glMatrixMode(GL_MODELVIEW)


def tick(value):
    glutPostRedisplay()
    glutTimerFunc(33, tick, 0)


def keyboard(key, x, y):
    if key == b"s":
        glShadeModel(GL_SMOOTH)
    elif key == b"f":
        glShadeModel(GL_FLAT)
    elif key == b"\x1b":
        sys.exit(0)
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(480, 360)
glutCreateWindow(b"spin")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutTimerFunc(33, tick, 0)
glutMainLoop()
