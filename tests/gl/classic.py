"""A classic fixed-function PyOpenGL program, as a course hands it out.

The test runs this file twice: as it is, on Mesa (an OSMesa context made current first),
and with its two import lines changed to `from phong.gl import *`.
"""
# ruff: noqa: F403, F405
from OpenGL.GL import *
from OpenGL.GLU import *

WIDTH, HEIGHT = 200, 150


def init():
    glClearColor(0.1, 0.1, 0.15, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_LIGHT1)
    glEnable(GL_NORMALIZE)
    glShadeModel(GL_SMOOTH)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, [1.0, 0.9, 0.8, 1.0])
    glLightfv(GL_LIGHT0, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glLightfv(GL_LIGHT1, GL_DIFFUSE, (0.2, 0.3, 0.6, 1.0))
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.2)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.1, 0.1, 0.1, 1.0])


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, w / h, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 2.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glLightfv(GL_LIGHT0, GL_POSITION, (2.0, 3.0, 4.0, 0.0))
    glLightfv(GL_LIGHT1, GL_POSITION, (-2.0, 0.5, 1.0, 1.0))
    glMaterialfv(GL_FRONT, GL_AMBIENT, (0.2, 0.1, 0.1, 1.0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.8, 0.3, 0.2, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.7, 0.7, 0.7, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 50.0)
    quad = gluNewQuadric()
    glPushMatrix()
    glTranslatef(-1.0, 0.0, 0.0)
    gluSphere(quad, 1.0, 40, 20)
    glPopMatrix()
    glPushMatrix()
    glTranslatef(1.3, -0.5, 0.0)
    glRotatef(-90.0, 1.0, 0.0, 0.0)
    glScalef(1.0, 1.0, 1.5)
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, (0.2, 0.6, 0.3, 1.0))
    gluCylinder(quad, 0.6, 0.0, 1.2, 32, 4)
    glPopMatrix()
    glBegin(GL_QUADS)
    glNormal3f(0.0, 1.0, 0.0)
    for i in range(-4, 4):
        for j in range(-4, 4):
            glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.5, 0.5, 0.5, 1.0) if (i + j) % 2 else
                         (0.9, 0.9, 0.9, 1.0))
            glVertex3f(i * 0.5, -1.0, j * 0.5)
            glVertex3f(i * 0.5, -1.0, j * 0.5 + 0.5)
            glVertex3f(i * 0.5 + 0.5, -1.0, j * 0.5 + 0.5)
            glVertex3f(i * 0.5 + 0.5, -1.0, j * 0.5)
    glEnd()
    glFlush()


def main():
    init()
    reshape(WIDTH, HEIGHT)
    display()
    return glReadPixels(0, 0, WIDTH, HEIGHT, GL_RGB, GL_UNSIGNED_BYTE)
