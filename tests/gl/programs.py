"""Fixed-function GL programs, each run on Mesa and on phong.gl by the conformance suite.

Each takes `g`, a namespace of GL/GLU/GLUT names (PyOpenGL's, or phong.gl), and draws one
frame. Together they cover the subset phong.gl implements.
"""

from __future__ import annotations

import math

import numpy as np

PROGRAMS: dict[str, tuple] = {}
# programs held to another bar: (tolerance /255, share of interior pixels allowed over it),
# the reason in their docstring (none today)
TOLERANCES: dict[str, tuple[int, float]] = {}
W, H = 160, 120


def program(width=W, height=H, tolerance=None):
    """Register a program; tolerance: (per-channel /255, share of interior pixels allowed
    over it) instead of the suite's bar."""
    def wrap(fn):
        PROGRAMS[fn.__name__] = (fn, width, height)
        if tolerance is not None:
            TOLERANCES[fn.__name__] = tolerance
        return fn

    return wrap


def setup_view(g, fovy=45.0, eye=(0.0, 0.0, 5.0), width=W, height=H, depth=True):
    g.glViewport(0, 0, width, height)
    g.glClearColor(0.05, 0.05, 0.1, 1.0)
    g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
    if depth:
        g.glEnable(g.GL_DEPTH_TEST)
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    g.gluPerspective(fovy, width / height, 0.5, 50.0)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()
    g.gluLookAt(*eye, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)


def grid(g, n=24, size=4.0, y=-1.0):
    """A floor of n x n quads in immediate mode, normal up."""
    step = size / n
    g.glNormal3f(0.0, 1.0, 0.0)
    g.glBegin(g.GL_QUADS)
    for i in range(n):
        for j in range(n):
            x0, z0 = -size / 2 + i * step, -size / 2 + j * step
            g.glVertex3f(x0, y, z0)
            g.glVertex3f(x0, y, z0 + step)
            g.glVertex3f(x0 + step, y, z0 + step)
            g.glVertex3f(x0 + step, y, z0)
    g.glEnd()


def material(g, face=None, ambient=(0.2, 0.2, 0.2, 1), diffuse=(0.8, 0.8, 0.8, 1),
             specular=(0, 0, 0, 1), emission=(0, 0, 0, 1), shininess=0.0):
    face = g.GL_FRONT_AND_BACK if face is None else face
    g.glMaterialfv(face, g.GL_AMBIENT, ambient)
    g.glMaterialfv(face, g.GL_DIFFUSE, diffuse)
    g.glMaterialfv(face, g.GL_SPECULAR, specular)
    g.glMaterialfv(face, g.GL_EMISSION, emission)
    g.glMaterialf(face, g.GL_SHININESS, shininess)


def sphere(g, r=1.0, slices=32, stacks=16):
    q = g.gluNewQuadric()
    g.gluQuadricNormals(q, g.GLU_SMOOTH)
    g.gluSphere(q, r, slices, stacks)


@program()
def eight_lights(g):
    setup_view(g)
    g.glEnable(g.GL_LIGHTING)
    colours = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (1, 0, 1), (0, 1, 1), (1, .5, 0),
               (.5, .5, 1)]
    for i, c in enumerate(colours):
        light = g.GL_LIGHT0 + i
        g.glEnable(light)
        a = 2 * math.pi * i / 8
        g.glLightfv(light, g.GL_POSITION, (3 * math.cos(a), 3 * math.sin(a), 2.0, 1.0))
        g.glLightfv(light, g.GL_DIFFUSE, (*[0.4 * x for x in c], 1.0))
        g.glLightfv(light, g.GL_SPECULAR, (*[0.5 * x for x in c], 1.0))
    material(g, specular=(0.6, 0.6, 0.6, 1), shininess=30)
    sphere(g, 1.2, 48, 24)


@program()
def spot_cutoff_exponent(g):
    setup_view(g, eye=(0.0, 3.0, 4.0))
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (0.3, 1.5, 0.0, 1.0))
    g.glLightfv(g.GL_LIGHT0, g.GL_SPOT_DIRECTION, (0.0, -1.0, 0.2))
    g.glLightf(g.GL_LIGHT0, g.GL_SPOT_CUTOFF, 35.0)
    g.glLightf(g.GL_LIGHT0, g.GL_SPOT_EXPONENT, 12.0)
    material(g)
    grid(g, 40)


def _attenuation(g, k0, k1, k2):
    setup_view(g, eye=(0.0, 3.0, 4.0))
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glLightModelfv(g.GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (0.0, 0.0, 0.0, 1.0))
    g.glLightf(g.GL_LIGHT0, g.GL_CONSTANT_ATTENUATION, k0)
    g.glLightf(g.GL_LIGHT0, g.GL_LINEAR_ATTENUATION, k1)
    g.glLightf(g.GL_LIGHT0, g.GL_QUADRATIC_ATTENUATION, k2)
    material(g, diffuse=(1, 1, 1, 1))
    grid(g, 40)


@program()
def attenuation_constant(g):
    _attenuation(g, 2.0, 0.0, 0.0)


@program()
def attenuation_linear(g):
    _attenuation(g, 0.0, 1.0, 0.0)


@program()
def attenuation_quadratic(g):
    _attenuation(g, 0.0, 0.0, 1.0)


@program()
def local_viewer(g):
    setup_view(g, eye=(0.0, 2.0, 3.0))
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glLightModeli(g.GL_LIGHT_MODEL_LOCAL_VIEWER, g.GL_TRUE)
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (0.0, 1.0, -1.0, 0.0))
    material(g, diffuse=(0.3, 0.3, 0.5, 1), specular=(1, 1, 1, 1), shininess=20)
    grid(g, 48)


@program()
def two_sided_back_material(g):
    setup_view(g, eye=(0.0, 0.5, 4.0))
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glLightModeli(g.GL_LIGHT_MODEL_TWO_SIDE, g.GL_TRUE)
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (1.0, 1.0, 2.0, 0.0))
    material(g, g.GL_FRONT, diffuse=(0.9, 0.2, 0.2, 1))
    material(g, g.GL_BACK, diffuse=(0.2, 0.9, 0.2, 1))
    q = g.gluNewQuadric()
    g.glRotatef(-70, 1, 0, 0)
    g.glTranslatef(0, 0, -1)
    g.gluCylinder(q, 1.0, 1.0, 2.0, 40, 4)  # open: its inside shows the back material


@program()
def separate_specular(g):
    setup_view(g)
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glLightModeli(g.GL_LIGHT_MODEL_COLOR_CONTROL, g.GL_SEPARATE_SPECULAR_COLOR)
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (1.0, 1.0, 1.0, 0.0))
    material(g, diffuse=(0.9, 0.6, 0.1, 1), specular=(1, 1, 1, 1), shininess=40)
    sphere(g, 1.3, 40, 20)


@program()
def color_material(g):
    setup_view(g)
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glEnable(g.GL_COLOR_MATERIAL)
    g.glColorMaterial(g.GL_FRONT_AND_BACK, g.GL_AMBIENT_AND_DIFFUSE)
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (0.0, 0.0, 1.0, 0.0))
    g.glNormal3f(0, 0, 1)
    g.glBegin(g.GL_QUADS)
    for i, c in enumerate([(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0)]):
        g.glColor3f(*c)
        x = -1.6 + 0.8 * i
        g.glVertex3f(x, -1, 0)
        g.glVertex3f(x + 0.7, -1, 0)
        g.glColor3f(1, 1, 1)
        g.glVertex3f(x + 0.7, 1, 0)
        g.glVertex3f(x, 1, 0)
    g.glEnd()


@program()
def flat_provoking_vertex(g):
    setup_view(g, depth=False)
    g.glShadeModel(g.GL_FLAT)
    colours = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (1, 0, 1), (0, 1, 1), (1, 1, 1),
               (.5, .5, .5)]
    for mode, y in ((g.GL_TRIANGLE_STRIP, 1.2), (g.GL_QUAD_STRIP, 0.0), (g.GL_POLYGON, -1.3)):
        g.glBegin(mode)
        for i, c in enumerate(colours[:6]):
            g.glColor3f(*c)
            if mode == g.GL_POLYGON:
                a = 2 * math.pi * i / 6
                g.glVertex3f(0.6 * math.cos(a), y + 0.5 * math.sin(a), 0)
            else:
                g.glVertex3f(-2 + 0.8 * (i // 2) * 2 / 2 + 0.4 * (i % 2) * 0, y + 0.4 * (i % 2), 0)
        g.glEnd()
    g.glBegin(g.GL_TRIANGLES)
    for i, c in enumerate(colours[:6]):
        g.glColor3f(*c)
        g.glVertex3f(1.0 + (i % 3) * 0.4 + (i // 3) * 0.8, 0.8 + (i % 3 == 1) * 0.6, 0)
    g.glEnd()


def _scaled_spheres(g, cap):
    setup_view(g)
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    if cap is not None:
        g.glEnable(cap)
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (1.0, 1.0, 1.0, 0.0))
    material(g, specular=(0.5, 0.5, 0.5, 1), shininess=20)
    g.glPushMatrix()
    g.glTranslatef(-1.2, 0, 0)
    g.glScalef(0.5, 0.5, 0.5)
    sphere(g, 2.0, 32, 16)
    g.glPopMatrix()
    g.glPushMatrix()
    g.glTranslatef(1.2, 0, 0)
    g.glScalef(2.0, 2.0, 2.0)
    sphere(g, 0.5, 32, 16)
    g.glPopMatrix()


@program()
def normalize_under_scaling(g):
    _scaled_spheres(g, g.GL_NORMALIZE)


@program()
def rescale_normal_under_scaling(g):
    _scaled_spheres(g, g.GL_RESCALE_NORMAL)


@program()
def unnormalized_normals_under_scaling(g):
    _scaled_spheres(g, None)


@program()
def light_before_and_after_view(g):
    g.glViewport(0, 0, W, H)
    g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
    g.glEnable(g.GL_DEPTH_TEST)
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    g.gluPerspective(45.0, W / H, 0.5, 50.0)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glEnable(g.GL_LIGHT1)
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (0.0, 0.0, 1.0, 0.0))  # eye space: a headlight
    g.glLightfv(g.GL_LIGHT0, g.GL_DIFFUSE, (0.5, 0.0, 0.0, 1.0))
    g.gluLookAt(3.0, 2.0, 4.0, 0, 0, 0, 0, 1, 0)
    g.glLightfv(g.GL_LIGHT1, g.GL_POSITION, (0.0, 3.0, 0.0, 1.0))  # world space
    g.glLightfv(g.GL_LIGHT1, g.GL_DIFFUSE, (0.0, 0.8, 0.3, 1.0))
    material(g)
    sphere(g, 1.0, 40, 20)
    grid(g, 20)


@program()
def directional_and_positional(g):
    setup_view(g, eye=(0.0, 2.0, 5.0))
    g.glEnable(g.GL_LIGHTING)
    for i, pos in enumerate([(-2.0, 1.0, 1.0, 0.0), (2.0, 0.5, 1.0, 1.0)]):
        g.glEnable(g.GL_LIGHT0 + i)
        g.glLightfv(g.GL_LIGHT0 + i, g.GL_POSITION, pos)
        g.glLightfv(g.GL_LIGHT0 + i, g.GL_DIFFUSE, (0.7, 0.7, 0.7, 1.0))
        g.glLightfv(g.GL_LIGHT0 + i, g.GL_SPECULAR, (1, 1, 1, 1.0))
    material(g, specular=(0.8, 0.8, 0.8, 1), shininess=50)
    sphere(g, 1.0, 48, 24)
    grid(g, 30)


@program()
def emission_alone(g):
    setup_view(g)
    g.glEnable(g.GL_LIGHTING)
    g.glLightModelfv(g.GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
    material(g, ambient=(0, 0, 0, 1), diffuse=(0, 0, 0, 1), emission=(0.2, 0.6, 0.9, 1))
    sphere(g, 1.2)


@program()
def shininess_0_and_128(g):
    setup_view(g)
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (1.0, 1.0, 2.0, 0.0))
    for x, n in ((-1.2, 0.0), (1.2, 128.0)):
        g.glPushMatrix()
        g.glTranslatef(x, 0, 0)
        material(g, diffuse=(0.4, 0.2, 0.2, 1), specular=(0.6, 0.6, 0.6, 1), shininess=n)
        sphere(g, 1.0, 40, 20)
        g.glPopMatrix()


@program()
def quadrics(g):
    setup_view(g, eye=(0.0, 2.0, 6.0))
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    material(g, diffuse=(0.3, 0.6, 0.9, 1), specular=(0.5, 0.5, 0.5, 1), shininess=16)
    q = g.gluNewQuadric()
    g.glPushMatrix()
    g.glTranslatef(-2, 0, 0)
    g.gluSphere(q, 0.8, 20, 12)
    g.glTranslatef(2, 0, 0)
    g.glRotatef(-90, 1, 0, 0)
    g.gluCylinder(q, 0.7, 0.3, 1.4, 24, 3)
    g.glTranslatef(2, 0, 0)
    g.gluQuadricNormals(q, g.GLU_FLAT)
    g.gluSphere(q, 0.8, 12, 8)
    g.glPopMatrix()
    g.glPushMatrix()
    g.glTranslatef(0, -1.5, 0)
    g.glRotatef(-90, 1, 0, 0)
    g.gluQuadricNormals(q, g.GLU_SMOOTH)
    g.gluDisk(q, 0.3, 1.0, 24, 3)
    g.glPopMatrix()


def _mesh_arrays():
    """A bumpy sphere as arrays: positions, normals, colours, triangle indices."""
    slices, stacks = 40, 20
    th, ph = np.meshgrid(np.linspace(0, 2 * np.pi, slices + 1),
                         np.linspace(0, np.pi, stacks + 1))
    n = np.stack([np.sin(ph) * np.cos(th), np.cos(ph), np.sin(ph) * np.sin(th)], -1)
    p = n * (1.0 + 0.08 * np.sin(5 * th) * np.sin(4 * ph))[..., None]
    c = 0.5 + 0.5 * n
    idx = []
    for i in range(stacks):
        for j in range(slices):
            a, b = i * (slices + 1) + j, (i + 1) * (slices + 1) + j
            idx += [a, b, a + 1, a + 1, b, b + 1]
    return (p.reshape(-1, 3).astype(np.float32), n.reshape(-1, 3).astype(np.float32),
            c.reshape(-1, 3).astype(np.float32), np.array(idx, dtype=np.uint32))


@program()
def client_arrays(g):
    setup_view(g)
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glEnable(g.GL_COLOR_MATERIAL)
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (1.0, 1.0, 2.0, 0.0))
    p, n, c, idx = _mesh_arrays()
    g.glEnableClientState(g.GL_VERTEX_ARRAY)
    g.glEnableClientState(g.GL_NORMAL_ARRAY)
    g.glEnableClientState(g.GL_COLOR_ARRAY)
    g.glVertexPointer(3, g.GL_FLOAT, 0, p)
    g.glNormalPointer(g.GL_FLOAT, 0, n)
    g.glColorPointer(3, g.GL_FLOAT, 0, c)
    g.glPushMatrix()
    g.glTranslatef(-1.1, 0, 0)
    g.glDrawElements(g.GL_TRIANGLES, len(idx), g.GL_UNSIGNED_INT, idx)
    g.glTranslatef(2.2, 0, 0)
    g.glRotatef(40, 0, 1, 0)
    g.glDrawArrays(g.GL_TRIANGLE_STRIP, 0, 41 * 6)
    g.glPopMatrix()
    g.glDisableClientState(g.GL_COLOR_ARRAY)
    g.glDisableClientState(g.GL_NORMAL_ARRAY)
    g.glDisableClientState(g.GL_VERTEX_ARRAY)


@program()
def display_lists(g):
    setup_view(g, eye=(0.0, 3.0, 6.0))
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (1.0, 2.0, 1.0, 0.0))
    base = g.glGenLists(2)
    g.glNewList(base, g.GL_COMPILE)
    material(g, diffuse=(0.9, 0.5, 0.2, 1), specular=(0.4, 0.4, 0.4, 1), shininess=20)
    sphere(g, 0.5, 24, 12)
    g.glEndList()
    g.glNewList(base + 1, g.GL_COMPILE)
    for i in range(3):
        g.glPushMatrix()
        g.glTranslatef(-1.5 + 1.5 * i, 0, 0)
        g.glCallList(base)
        g.glPopMatrix()
    g.glEndList()
    for z in (-1.0, 1.0):
        g.glPushMatrix()
        g.glTranslatef(0, 0, z)
        g.glCallList(base + 1)
        g.glPopMatrix()


@program()
def immediate_mode_smooth(g):
    setup_view(g, eye=(0.0, 0.0, 4.0))
    g.glBegin(g.GL_TRIANGLES)
    for (x, y), c in zip([(-1.5, -1), (1.5, -1.2), (0.2, 1.3)], [(1, 0, 0), (0, 1, 0),
                                                                   (0, 0, 1)], strict=True):
        g.glColor3f(*c)
        g.glVertex2f(x, y)
    g.glEnd()
    g.glBegin(g.GL_TRIANGLE_FAN)
    g.glColor3f(1, 1, 1)
    g.glVertex3f(1.6, 0.8, -1)
    for k in range(7):
        a = k * math.pi / 6
        g.glColor3f(0.5 + 0.5 * math.cos(a), 0.5, 0.5 + 0.5 * math.sin(a))
        g.glVertex3f(1.6 + 0.7 * math.cos(a), 0.8 + 0.7 * math.sin(a), -1)
    g.glEnd()


@program()
def glut_solids(g):
    setup_view(g, eye=(0.0, 2.0, 7.0))
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    material(g, diffuse=(0.7, 0.7, 0.3, 1), specular=(0.5, 0.5, 0.5, 1), shininess=30)
    for x, draw in ((-2.4, lambda: g.glutSolidTeapot(0.7)),
                    (-0.8, lambda: g.glutSolidTorus(0.2, 0.6, 16, 24)),
                    (0.8, lambda: g.glutSolidCone(0.6, 1.2, 20, 4)),
                    (2.4, lambda: g.glutSolidSphere(0.6, 24, 12))):
        g.glPushMatrix()
        g.glTranslatef(x, 0, 0)
        draw()
        g.glPopMatrix()
    g.glPushMatrix()
    g.glTranslatef(0, -1.6, 0)
    g.glRotatef(30, 1, 1, 0)
    g.glutSolidCube(0.8)
    g.glPopMatrix()


def _glut_polyhedra(g, shade, draws, distance):
    """freeglut's flat-normalled polyhedra, rotated, lit by a positional light with a local
    viewer (so that a face's vertices light differently: GL_SMOOTH blends them, GL_FLAT takes
    the last) and a coloured directional one, back faces culled (a reversed winding shows).
    GL_FLAT shows each solid's other side (turned half round an axis square to the line of
    sight): between them the two programs see most faces; those edge-on to both are left to
    the vertex-for-vertex comparison with freeglut in tests/test_gl_shapes.py."""
    setup_view(g, eye=(0.0, 0.5, distance), width=240)
    g.glShadeModel(shade)
    g.glEnable(g.GL_CULL_FACE)
    g.glEnable(g.GL_LIGHTING)
    g.glLightModeli(g.GL_LIGHT_MODEL_LOCAL_VIEWER, g.GL_TRUE)
    for light, position, diffuse in ((g.GL_LIGHT0, (2.0, 3.0, 3.0, 1.0), (0.9, 0.9, 0.8, 1)),
                                     (g.GL_LIGHT1, (-1.0, -0.5, 0.8, 0.0), (0.2, 0.3, 0.6, 1))):
        g.glEnable(light)
        g.glLightfv(light, g.GL_POSITION, position)
        g.glLightfv(light, g.GL_DIFFUSE, diffuse)
        g.glLightfv(light, g.GL_SPECULAR, diffuse)
    material(g, diffuse=(0.8, 0.5, 0.3, 1), specular=(0.7, 0.7, 0.7, 1), shininess=12)
    for k, (x, draw) in enumerate(draws):
        g.glPushMatrix()
        g.glTranslatef(x, 0.0, 0.0)
        if shade == g.GL_FLAT:      # the eye is at (-x, 0.5, distance) from the solid
            g.glRotatef(180.0, distance, 0.0, x)
        g.glRotatef(35.0 + 40.0 * k, 1.0, 0.6, 0.2)
        draw()
        g.glPopMatrix()


def _platonic(g, shade):
    _glut_polyhedra(g, shade, ((-2.4, g.glutSolidTetrahedron), (0.0, g.glutSolidOctahedron),
                               (2.4, g.glutSolidIcosahedron)), 4.6)


def _polyhedra(g, shade):
    def sponge():
        g.glutSolidSierpinskiSponge(3, (0.0, 0.1, 0.0), 1.7)

    _glut_polyhedra(g, shade, ((-3.3, g.glutSolidDodecahedron),
                               (0.0, g.glutSolidRhombicDodecahedron), (3.2, sponge)), 6.6)


@program(240, H)
def glut_platonic_smooth(g):
    _platonic(g, g.GL_SMOOTH)


@program(240, H)
def glut_platonic_flat(g):
    _platonic(g, g.GL_FLAT)


@program(240, H)
def glut_polyhedra_smooth(g):
    _polyhedra(g, g.GL_SMOOTH)


@program(240, H)
def glut_polyhedra_flat(g):
    _polyhedra(g, g.GL_FLAT)


@program()
def depth_func_cull_front_face(g):
    setup_view(g)
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glEnable(g.GL_CULL_FACE)
    g.glCullFace(g.GL_FRONT)  # the inside of the sphere shows
    material(g, diffuse=(0.5, 0.7, 0.9, 1))
    g.glLightModeli(g.GL_LIGHT_MODEL_TWO_SIDE, g.GL_TRUE)
    sphere(g, 1.2, 32, 16)
    g.glDisable(g.GL_CULL_FACE)
    g.glFrontFace(g.GL_CW)
    g.glDepthFunc(g.GL_GREATER)
    g.glClearDepth(0.0)
    g.glClear(g.GL_DEPTH_BUFFER_BIT)
    g.glTranslatef(1.5, 0, 0)
    sphere(g, 0.6, 24, 12)


@program(200, 100)
def viewport_and_ortho(g):
    g.glClearColor(0.2, 0.2, 0.2, 1)
    g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
    g.glEnable(g.GL_DEPTH_TEST)
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    for vx, ortho in ((0, True), (100, False)):
        g.glViewport(vx, 0, 100, 100)
        g.glMatrixMode(g.GL_PROJECTION)
        g.glLoadIdentity()
        if ortho:
            g.glOrtho(-1.5, 1.5, -1.5, 1.5, -10, 10)
        else:
            g.glFrustum(-0.3, 0.3, -0.3, 0.3, 1.0, 20.0)
        g.glMatrixMode(g.GL_MODELVIEW)
        g.glLoadIdentity()
        g.glTranslatef(0, 0, -4)
        g.glRotatef(30, 1, 0, 0)
        material(g, diffuse=(0.9, 0.9, 0.9, 1), specular=(0.3, 0.3, 0.3, 1), shininess=10)
        sphere(g, 1.3, 32, 16)


@program()
def rects_2d(g):
    """A 2D program: glOrtho2D, glRect, glColor3ub, glPixelStorei, no lighting."""
    g.glPixelStorei(g.GL_PACK_ALIGNMENT, 1)
    g.glClearColor(1.0, 1.0, 1.0, 1.0)
    g.glClear(g.GL_COLOR_BUFFER_BIT)
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    g.gluOrtho2D(0.0, W, 0.0, H)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()
    for i in range(6):
        g.glColor3ub(40 * i, 255 - 40 * i, 128)
        g.glRectf(10 + 20 * i, 10 + 10 * i, 40 + 20 * i, 60 + 8 * i)
    g.glColor3f(0.0, 0.0, 0.0)
    g.glRecti(100, 90, 150, 110)


@program()
def color_material_modes(g):
    """glColorMaterial tracking each parameter in turn, front only and both faces."""
    setup_view(g)
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (1.0, 1.0, 2.0, 0.0))
    g.glLightfv(g.GL_LIGHT0, g.GL_AMBIENT, (0.3, 0.3, 0.3, 1.0))
    material(g, specular=(0.5, 0.5, 0.5, 1), shininess=20)
    g.glEnable(g.GL_COLOR_MATERIAL)
    modes = [(g.GL_FRONT, g.GL_DIFFUSE), (g.GL_FRONT_AND_BACK, g.GL_AMBIENT),
             (g.GL_FRONT, g.GL_SPECULAR), (g.GL_FRONT_AND_BACK, g.GL_EMISSION)]
    for i, (face, mode) in enumerate(modes):
        g.glColorMaterial(face, mode)
        g.glColor3f(0.9 * (i % 2), 0.5, 0.9 * (i // 2))
        g.glPushMatrix()
        g.glTranslatef(-1.8 + 1.2 * i, 0, 0)
        sphere(g, 0.55, 24, 12)
        g.glPopMatrix()


@program()
def flat_lit_two_sided(g):
    """GL_FLAT with lighting on both faces: the provoking vertex's lit colour per face."""
    setup_view(g, eye=(0.0, 0.5, 4.0))
    g.glShadeModel(g.GL_FLAT)
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glLightModeli(g.GL_LIGHT_MODEL_TWO_SIDE, g.GL_TRUE)
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (1.0, 2.0, 2.0, 1.0))
    material(g, g.GL_FRONT, diffuse=(0.9, 0.5, 0.2, 1))
    material(g, g.GL_BACK, diffuse=(0.2, 0.5, 0.9, 1))
    q = g.gluNewQuadric()
    g.glRotatef(-60, 1, 0, 0)
    g.glTranslatef(0, 0, -1)
    g.gluCylinder(q, 1.0, 0.6, 2.0, 16, 3)


@program()
def spot_on_directional_light(g):
    """Mesa applies a spot cone to a directional light too (cutoff != 180)."""
    setup_view(g, eye=(0.0, 3.0, 4.0))
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (0.0, 1.0, 0.3, 0.0))
    g.glLightfv(g.GL_LIGHT0, g.GL_SPOT_DIRECTION, (0.0, -1.0, 0.0))
    g.glLightf(g.GL_LIGHT0, g.GL_SPOT_CUTOFF, 40.0)
    g.glLightf(g.GL_LIGHT0, g.GL_SPOT_EXPONENT, 5.0)
    material(g)
    grid(g, 20)


@program(64, 64)
def draw_arrays_from_an_offset(g):
    """glDrawArrays(GL_QUADS, first > 0, 4) of one smooth quad: split as glBegin splits it."""
    p = np.array([[-40, -40, 0], [-32, -32, 0], [32, -32, 0], [32, 32, 0], [-32, 32, 0]],
                 dtype=np.float32)
    c = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1]], dtype=np.float32)
    g.glViewport(0, 0, 64, 64)
    g.glClear(g.GL_COLOR_BUFFER_BIT)
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    g.glOrtho(-40, 40, -40, 40, -1, 1)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()
    g.glRotatef(10, 0, 0, 1)
    g.glEnableClientState(g.GL_VERTEX_ARRAY)
    g.glEnableClientState(g.GL_COLOR_ARRAY)
    g.glVertexPointer(3, g.GL_FLOAT, 0, p)
    g.glColorPointer(3, g.GL_FLOAT, 0, c)
    g.glDrawArrays(g.GL_QUADS, 1, 4)
    g.glDisableClientState(g.GL_COLOR_ARRAY)
    g.glDisableClientState(g.GL_VERTEX_ARRAY)


def _shadow_matrix(plane, light):
    """The classic planar projected-shadow matrix (column-major, as glMultMatrixf takes):
    projects onto `plane` (a, b, c, d) from `light` (x, y, z, w). Singular by design."""
    p, l = np.asarray(plane, float), np.asarray(light, float)
    m = np.dot(p, l) * np.eye(4) - np.outer(l, p)
    return m.T.reshape(-1)


def _dome(g, r=0.5, n=12):
    """A sphere's cap down to 60 degrees from its pole, as quads with smooth normals: an open
    surface that a flattening does not fold onto itself (and, stopping short of the equator,
    does not turn into slivers, whose Gouraud colours hang on the last bit of rasterization)."""
    g.glBegin(g.GL_QUADS)
    for i in range(n):
        for j in range(2 * n):
            for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                t = (i + di) / n * math.pi / 3  # from the pole down to 60 degrees
                p = (j + dj) / (2 * n) * 2 * math.pi
                nx, ny, nz = math.sin(t) * math.cos(p), math.cos(t), -math.sin(t) * math.sin(p)
                g.glNormal3f(nx, ny, nz)
                g.glVertex3f(r * nx, r * ny, r * nz)
    g.glEnd()


@program()
def planar_shadow_and_flattened(g):
    """A singular modelview draws as in GL: a sphere's shadow by the projected-shadow matrix
    (lighting off, as shadow programs draw it), and a lit dome flattened by glScalef(1, 0, 1)
    (Mesa's identity normal matrix). Lighting under the projective shadow matrix itself is
    left out: its normal matrix, the inverse of a singular matrix, is undefined in GL, and
    Mesa's float32 elimination returns rounding noise for it."""
    setup_view(g, eye=(0.5, 3.0, 5.0))
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    light = (1.5, 3.0, 1.0, 1.0)
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, light)
    material(g, diffuse=(0.8, 0.6, 0.3, 1), specular=(0.5, 0.5, 0.5, 1), shininess=20)
    grid(g, 16, 5.0, -1.0)
    g.glPushMatrix()
    g.glTranslatef(-0.8, 0.0, 0.0)
    sphere(g, 0.6, 24, 12)
    g.glPopMatrix()
    g.glPushMatrix()
    g.glMultMatrixf(_shadow_matrix((0.0, 1.0, 0.0, 0.99), light))  # just above the floor
    g.glTranslatef(-0.8, 0.0, 0.0)
    g.glDisable(g.GL_LIGHTING)
    g.glColor3f(0.1, 0.1, 0.15)
    sphere(g, 0.6, 24, 12)
    g.glEnable(g.GL_LIGHTING)
    g.glPopMatrix()
    g.glPushMatrix()
    g.glTranslatef(1.3, 0.2, 0.2)
    g.glScalef(1.0, 0.0, 1.0)
    material(g, diffuse=(0.3, 0.7, 0.9, 1), specular=(0.4, 0.4, 0.4, 1), shininess=10)
    _dome(g, 0.6)
    g.glPopMatrix()


@program()
def homogeneous_vertices_lit(g):
    """glVertex4f with w != 1 under a point light and a local viewer: Mesa lights the
    undivided eye-space x, y, z (the vector to the light is P_light - V without V / w), so a
    floor given at w = 2 and one given at w = 0.5 light apart though they lie in one plane."""
    setup_view(g, eye=(0.0, 2.5, 5.0))
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glLightModeli(g.GL_LIGHT_MODEL_LOCAL_VIEWER, g.GL_TRUE)
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (0.0, 1.0, 0.5, 1.0))
    g.glLightf(g.GL_LIGHT0, g.GL_LINEAR_ATTENUATION, 0.3)
    material(g, diffuse=(0.7, 0.7, 0.5, 1), specular=(0.6, 0.6, 0.6, 1), shininess=16)
    n, size = 16, 2.0
    step = size / n
    g.glNormal3f(0.0, 1.0, 0.0)
    g.glBegin(g.GL_QUADS)
    for x0, w in ((-2.0, 2.0), (0.0, 0.5)):
        for i in range(n):
            for j in range(n):
                xa, za = x0 + i * step, -1.0 + j * step
                for dx, dz in ((0, 0), (0, step), (step, step), (step, 0)):
                    g.glVertex4f((xa + dx) * w, -1.0 * w, (za + dz) * w, w)
    g.glEnd()


def _decal(g, offset=None, factor=-1.0, units=-1.0, tilt=35.0):
    """A tilted grey quad, then a coplanar red decal quad on it with other vertices (its own
    triangles, so depths differ by rounding and z-fight), drawn with `offset` on or off."""
    setup_view(g, eye=(0.0, 0.0, 4.0))
    g.glRotatef(tilt, 1.0, 0.0, 0.0)
    g.glRotatef(20.0, 0.0, 1.0, 0.0)
    g.glColor3f(0.5, 0.5, 0.5)
    g.glBegin(g.GL_QUADS)
    for x, y in ((-1.5, -1.5), (1.5, -1.5), (1.5, 1.5), (-1.5, 1.5)):
        g.glVertex3f(x, y, 0.0)
    g.glEnd()
    if offset:
        g.glEnable(g.GL_POLYGON_OFFSET_FILL)
        g.glPolygonOffset(factor, units)
    g.glColor3f(0.9, 0.1, 0.1)
    g.glBegin(g.GL_TRIANGLE_FAN)  # a hexagon: its triangles cross the quad's diagonal
    for k in range(6):
        a = 2 * math.pi * k / 6 + 0.3
        g.glVertex3f(1.1 * math.cos(a), 1.1 * math.sin(a), 0.0)
    g.glEnd()
    g.glDisable(g.GL_POLYGON_OFFSET_FILL)


@program()
def decal_offset_both(g):
    """glPolygonOffset(-1, -1) pulls the decal in front: no z-fighting."""
    _decal(g, True, -1.0, -1.0)


@program()
def decal_offset_factor_only(g):
    _decal(g, True, -2.0, 0.0)


@program()
def decal_offset_units_only(g):
    _decal(g, True, 0.0, -4.0)


@program()
def decal_offset_pushed_behind(g):
    """A positive offset pushes the decal behind the quad: the quad hides it."""
    _decal(g, True, 1.0, 1.0)


@program()
def decal_offset_steep(g):
    """A steep plane: the factor term dominates (m is large)."""
    _decal(g, True, -1.0, -1.0, tilt=75.0)


from gl import textured as _textured  # noqa: E402,F401  (the texturing programs register here)
