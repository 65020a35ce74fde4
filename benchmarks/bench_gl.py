"""phong.gl against Mesa llvmpipe: the same GL program, timed side by side in one run.

    python benchmarks/bench_gl.py [--quick]

Each row of the first table draws a mesh from client arrays (glDrawElements, GL_TRIANGLES)
with fixed-function lighting, then glFinish; the second table runs classic programs made
of many small draws (a height field of strips with GLU quadrics, immediate mode under
GL_COLOR_MATERIAL, quadrics with material changes, line plots, wire solids, material
changes between small glBegin/glEnd blocks, display lists, two-sided lighting, GL_NORMALIZE
under scaling, spot lights; `--classics` runs only that table). ms per frame is the median over
repeats, after a warm-up frame. Ratio = phong.gl / Mesa (below 1.0: phong.gl faster). Two
last lines time single calls: a glNormal3f/glVertex3f pair, the push/translate/rotate/pop
that frames each object, a small draw call, glMaterialfv, glColor3f under colour material,
a gluSphere (fastest of 3 runs; `--calls` runs only those).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))

from gl.mesa import mesa_context, mesa_namespace  # noqa: E402

from phong import gl  # noqa: E402
from phong.scene.shapes import sphere  # noqa: E402

MODELS = ROOT.parent / "shared" / "models"


def sphere_arrays(n_triangles: int):
    slices = int(round(np.sqrt(n_triangles)))
    m = sphere(slices=slices, stacks=n_triangles // (2 * slices) + 1)
    return m.positions, m.normals, m.faces.astype(np.uint32).reshape(-1)


def bunny_arrays():
    from phong.io import load_mesh_file
    from phong.scene.mesh import with_normals

    m = with_normals(load_mesh_file(MODELS / "stanford-bunny.obj")[0].mesh)
    p = (m.positions - m.positions.mean(axis=0)) / np.ptp(m.positions, axis=0).max() * 2.5
    return p.astype(np.float32), m.normals, m.faces.astype(np.uint32).reshape(-1)


def make_program(arrays, w, h, n_lights, shading):
    p, n, idx = arrays

    def setup(g):
        g.glViewport(0, 0, w, h)
        g.glEnable(g.GL_DEPTH_TEST)
        g.glEnable(g.GL_LIGHTING)
        g.glShadeModel(g.GL_FLAT if shading == "flat" else g.GL_SMOOTH)
        g.glMatrixMode(g.GL_PROJECTION)
        g.glLoadIdentity()
        g.gluPerspective(40.0, w / h, 0.5, 20.0)
        g.glMatrixMode(g.GL_MODELVIEW)
        g.glLoadIdentity()
        g.gluLookAt(0, 0, 4, 0, 0, 0, 0, 1, 0)
        for i in range(n_lights):
            a = 2 * np.pi * i / max(n_lights, 1)
            g.glEnable(g.GL_LIGHT0 + i)
            g.glLightfv(g.GL_LIGHT0 + i, g.GL_POSITION, (3 * np.cos(a), 2.0, 3 * np.sin(a), 1.0))
            g.glLightfv(g.GL_LIGHT0 + i, g.GL_DIFFUSE, (0.3, 0.3, 0.3, 1.0))
            g.glLightfv(g.GL_LIGHT0 + i, g.GL_SPECULAR, (0.3, 0.3, 0.3, 1.0))
        g.glMaterialfv(g.GL_FRONT_AND_BACK, g.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
        g.glMaterialf(g.GL_FRONT_AND_BACK, g.GL_SHININESS, 30.0)
        g.glEnableClientState(g.GL_VERTEX_ARRAY)
        g.glEnableClientState(g.GL_NORMAL_ARRAY)
        g.glVertexPointer(3, g.GL_FLOAT, 0, p)
        g.glNormalPointer(g.GL_FLOAT, 0, n)

    def frame(g):
        g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
        g.glDrawElements(g.GL_TRIANGLES, idx.size, g.GL_UNSIGNED_INT, idx)
        g.glFinish()

    return setup, frame


def lit_view(g, w, h, n_lights=1):
    g.glViewport(0, 0, w, h)
    g.glEnable(g.GL_DEPTH_TEST)
    g.glEnable(g.GL_LIGHTING)
    for i in range(n_lights):
        g.glEnable(g.GL_LIGHT0 + i)
        g.glLightfv(g.GL_LIGHT0 + i, g.GL_POSITION, (np.cos(i), 2.0, np.sin(i), 1.0))
        g.glLightfv(g.GL_LIGHT0 + i, g.GL_DIFFUSE, (0.4, 0.4, 0.4, 1.0))
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    g.gluPerspective(40.0, w / h, 0.5, 20.0)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()
    g.gluLookAt(0, 1, 6, 0, 0, 0, 0, 1, 0)


def height_field_program(n=64):
    """A 64 x 64 height field as 63 glDrawElements(GL_TRIANGLE_STRIP) rows, a gluCylinder
    and a gluSphere: many small indexed draws."""
    x = np.linspace(-2, 2, n)
    gx, gz = np.meshgrid(x, x)
    gy = 0.3 * np.sin(2 * gx) * np.cos(2 * gz) - 1.0
    p = np.stack([gx, gy, gz], -1).reshape(-1, 3).astype(np.float32)
    nrm = np.tile(np.float32([0.0, 1.0, 0.0]), (n * n, 1))
    rows = [np.stack([np.arange(n) + r * n, np.arange(n) + (r + 1) * n], 1).reshape(-1)
            .astype(np.uint32) for r in range(n - 1)]

    def setup(g):
        lit_view(g, 640, 480, 2)

    def frame(g):
        g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
        g.glEnableClientState(g.GL_VERTEX_ARRAY)
        g.glEnableClientState(g.GL_NORMAL_ARRAY)
        g.glVertexPointer(3, g.GL_FLOAT, 0, p)
        g.glNormalPointer(g.GL_FLOAT, 0, nrm)
        for idx in rows:
            g.glDrawElements(g.GL_TRIANGLE_STRIP, idx.size, g.GL_UNSIGNED_INT, idx)
        g.glDisableClientState(g.GL_VERTEX_ARRAY)
        g.glDisableClientState(g.GL_NORMAL_ARRAY)
        q = g.gluNewQuadric()
        g.gluCylinder(q, 0.3, 0.3, 1.0, 24, 4)
        g.gluSphere(q, 0.5, 24, 16)
        g.glFinish()

    return setup, frame


def colour_material_program(n=3300):
    """~10,000 glColor3f / glNormal3f / glVertex3f calls in one glBegin(GL_TRIANGLES), under
    GL_COLOR_MATERIAL."""
    def setup(g):
        lit_view(g, 640, 480)
        g.glEnable(g.GL_COLOR_MATERIAL)

    def frame(g):
        g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
        g.glBegin(g.GL_TRIANGLES)
        for i in range(n):
            g.glColor3f((i % 7) / 7.0, 0.5, 0.2)
            g.glNormal3f(0.0, 0.0, 1.0)
            g.glVertex3f((i % 50) / 25.0 - 1.0, (i // 50) / 33.0 - 1.0, 0.0)
        g.glEnd()
        g.glFinish()

    return setup, frame


def quadrics_program():
    """Twenty gluSphere / gluCylinder calls, each with its own glMaterialfv and matrix."""
    def setup(g):
        lit_view(g, 640, 480)

    def frame(g):
        g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
        q = g.gluNewQuadric()
        for i in range(20):
            g.glMaterialfv(g.GL_FRONT, g.GL_DIFFUSE, (0.1 * (i % 10), 0.5, 0.3, 1.0))
            g.glPushMatrix()
            g.glTranslatef((i % 5) - 2.0, (i // 5) - 2.0, 0.0)
            if i % 2:
                g.gluSphere(q, 0.4, 20, 16)
            else:
                g.gluCylinder(q, 0.3, 0.3, 0.6, 20, 4)
            g.glPopMatrix()
        g.glFinish()

    return setup, frame


def lines_program(n=500):
    """A plot as classic programs draw one: 500 glBegin(GL_LINE_STRIP) curves of 20 points
    with a glColor each, a GL_LINES grid, and 200 glPointSize(3) points."""
    import math

    def setup(g):
        g.glClearColor(0.0, 0.0, 0.0, 1.0)
        g.glMatrixMode(g.GL_PROJECTION)
        g.glLoadIdentity()
        g.glOrtho(0.0, 1.0, -1.0, 1.0, -1.0, 1.0)
        g.glMatrixMode(g.GL_MODELVIEW)
        g.glLoadIdentity()

    def frame(g):
        g.glClear(g.GL_COLOR_BUFFER_BIT)
        g.glColor3f(0.3, 0.3, 0.3)
        g.glBegin(g.GL_LINES)
        for k in range(21):
            g.glVertex2f(k / 20.0, -1.0)
            g.glVertex2f(k / 20.0, 1.0)
            g.glVertex2f(0.0, k / 10.0 - 1.0)
            g.glVertex2f(1.0, k / 10.0 - 1.0)
        g.glEnd()
        for i in range(n):
            g.glColor3f(i / n, 1.0 - i / n, 0.5)
            g.glBegin(g.GL_LINE_STRIP)
            for j in range(20):
                x = j / 19.0
                g.glVertex2f(x, 0.9 * math.sin(6.0 * x + i * 0.05) * (i / n))
            g.glEnd()
        g.glPointSize(3.0)
        g.glBegin(g.GL_POINTS)
        for k in range(200):
            g.glVertex2f(k / 200.0, math.cos(k * 0.1) * 0.5)
        g.glEnd()
        g.glFinish()

    return setup, frame


def wire_program():
    """Ten GLUT wire solids a frame (teapot, spheres, tori, cubes), lit, width-2 lines."""
    def setup(g):
        lit_view(g, 640, 480)
        g.glLineWidth(2.0)

    def frame(g):
        g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
        for i in range(10):
            g.glPushMatrix()
            g.glTranslatef((i % 5) - 2.0, (i // 5) * 2.0 - 1.0, 0.0)
            [lambda: g.glutWireTeapot(0.5), lambda: g.glutWireSphere(0.5, 16, 12),
             lambda: g.glutWireTorus(0.15, 0.4, 10, 20), lambda: g.glutWireCube(0.7)][i % 4]()
            g.glPopMatrix()
        g.glFinish()

    return setup, frame


def material_blocks_program(n=400):
    """Hundreds of small glBegin(GL_QUADS)/glEnd blocks, a glMaterialfv before each (a
    checkerboard of tiles, each its own colour), as classic programs draw a board."""
    def setup(g):
        lit_view(g, 640, 480)

    def frame(g):
        g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
        side = int(np.sqrt(n))
        step = 4.0 / side
        for i in range(side):
            for j in range(side):
                g.glMaterialfv(g.GL_FRONT, g.GL_DIFFUSE,
                               (0.2 + 0.6 * ((i + j) % 2), 0.3, 0.2 + 0.03 * i, 1.0))
                x, z = -2.0 + i * step, -2.0 + j * step
                g.glBegin(g.GL_QUADS)
                g.glNormal3f(0.0, 1.0, 0.0)
                g.glVertex3f(x, -1.0, z)
                g.glVertex3f(x, -1.0, z + step)
                g.glVertex3f(x + step, -1.0, z + step)
                g.glVertex3f(x + step, -1.0, z)
                g.glEnd()
        g.glFinish()

    return setup, frame


def display_list_program(copies=100):
    """One display list (a lit gluSphere and a small quad strip) compiled once and called
    100 times a frame, each under its own glPushMatrix/glTranslatef/glRotatef."""
    state = {}

    def setup(g):
        lit_view(g, 640, 480)
        state["list"] = g.glGenLists(1)
        g.glNewList(state["list"], g.GL_COMPILE)
        q = g.gluNewQuadric()
        g.gluSphere(q, 0.15, 12, 8)
        g.glBegin(g.GL_QUAD_STRIP)
        for k in range(9):
            g.glNormal3f(0.0, 0.0, 1.0)
            g.glVertex3f(-0.2 + 0.05 * k, -0.3, 0.0)
            g.glVertex3f(-0.2 + 0.05 * k, -0.2, 0.0)
        g.glEnd()
        g.glEndList()

    def frame(g):
        g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
        for i in range(copies):
            g.glPushMatrix()
            g.glTranslatef((i % 10) * 0.45 - 2.0, (i // 10) * 0.45 - 2.0, 0.0)
            g.glRotatef(7.0 * i, 0.0, 1.0, 0.0)
            g.glCallList(state["list"])
            g.glPopMatrix()
        g.glFinish()

    return setup, frame


def two_sided_program(n=48):
    """A two-sided lit surface (GL_LIGHT_MODEL_TWO_SIDE, a back material): an open,
    rippled tube seen inside and out, as glBegin(GL_QUAD_STRIP) rings."""
    import math

    def setup(g):
        lit_view(g, 640, 480, 2)
        g.glLightModeli(g.GL_LIGHT_MODEL_TWO_SIDE, g.GL_TRUE)
        g.glMaterialfv(g.GL_BACK, g.GL_DIFFUSE, (0.9, 0.4, 0.2, 1.0))
        g.glMaterialfv(g.GL_FRONT, g.GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
        g.glMaterialf(g.GL_FRONT, g.GL_SHININESS, 30.0)

    def frame(g):
        g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
        g.glPushMatrix()
        g.glRotatef(35.0, 1.0, 0.0, 0.0)
        g.glRotatef(30.0, 0.0, 1.0, 0.0)
        for r in range(n):
            y0, y1 = -1.5 + 3.0 * r / n, -1.5 + 3.0 * (r + 1) / n
            g.glBegin(g.GL_QUAD_STRIP)
            for k in range(n + 1):
                a = 2.0 * math.pi * k / n * 0.8
                g.glNormal3f(math.cos(a), 0.0, math.sin(a))
                for y in (y0, y1):
                    rad = 1.0 + 0.1 * math.sin(3.0 * a + 2.0 * y)
                    g.glVertex3f(rad * math.cos(a), y, rad * math.sin(a))
            g.glEnd()
        g.glPopMatrix()
        g.glFinish()

    return setup, frame


def normalize_program():
    """GL_NORMALIZE under glScalef: 30 GLUT solids (spheres, cubes, tori, cones) scaled
    unevenly, a material each."""
    def setup(g):
        lit_view(g, 640, 480)
        g.glEnable(g.GL_NORMALIZE)

    def frame(g):
        g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
        for i in range(30):
            g.glMaterialfv(g.GL_FRONT, g.GL_DIFFUSE, (0.3 + 0.02 * i, 0.5, 0.7 - 0.02 * i, 1.0))
            g.glPushMatrix()
            g.glTranslatef((i % 6) * 0.8 - 2.0, (i // 6) * 0.8 - 1.6, 0.0)
            g.glScalef(0.5 + 0.05 * (i % 4), 1.2 - 0.1 * (i % 3), 0.7)
            [lambda: g.glutSolidSphere(0.3, 16, 12), lambda: g.glutSolidCube(0.4),
             lambda: g.glutSolidTorus(0.08, 0.25, 10, 16),
             lambda: g.glutSolidCone(0.25, 0.5, 16, 4)][i % 4]()
            g.glPopMatrix()
        g.glFinish()

    return setup, frame


def spot_program():
    """Two spot lights (cutoff, exponent, attenuation) over a floor of gluDisk tiles and a
    row of gluCylinder/gluSphere pairs."""
    def setup(g):
        lit_view(g, 640, 480, 0)
        for i, x in enumerate((-1.0, 1.0)):
            light = g.GL_LIGHT0 + i
            g.glEnable(light)
            g.glLightfv(light, g.GL_POSITION, (x, 2.5, 1.0, 1.0))
            g.glLightfv(light, g.GL_SPOT_DIRECTION, (0.0, -1.0, -0.3))
            g.glLightf(light, g.GL_SPOT_CUTOFF, 35.0)
            g.glLightf(light, g.GL_SPOT_EXPONENT, 8.0)
            g.glLightf(light, g.GL_LINEAR_ATTENUATION, 0.2)

    def frame(g):
        g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
        q = g.gluNewQuadric()
        for i in range(25):
            g.glPushMatrix()
            g.glTranslatef((i % 5) * 0.9 - 1.8, -1.0, (i // 5) * 0.9 - 2.5)
            g.glRotatef(-90.0, 1.0, 0.0, 0.0)
            g.gluDisk(q, 0.0, 0.45, 24, 3)
            g.glPopMatrix()
        for i in range(6):
            g.glPushMatrix()
            g.glTranslatef(i * 0.7 - 1.75, -1.0, -0.5)
            g.glRotatef(-90.0, 1.0, 0.0, 0.0)
            g.gluCylinder(q, 0.15, 0.15, 0.8, 20, 4)
            g.glTranslatef(0.0, 0.0, 1.0)
            g.gluSphere(q, 0.2, 20, 12)
            g.glPopMatrix()
        g.glFinish()

    return setup, frame


CLASSICS = [("height field: 63 strips + 2 quadrics", height_field_program),
            ("10k immediate calls, colour material", colour_material_program),
            ("20 quadrics, a material each", quadrics_program),
            ("500 line strips + grid + 200 points", lines_program),
            ("10 GLUT wire solids, width 2", wire_program),
            ("400 glBegin/glEnd quads, a glMaterial each", material_blocks_program),
            ("a display list called 100 times", display_list_program),
            ("two-sided lit tube, 48 quad strips", two_sided_program),
            ("GL_NORMALIZE: 30 scaled GLUT solids", normalize_program),
            ("2 spot lights, 25 disks + 12 quadrics", spot_program)]


def median_ms(frame, g, repeats):
    frame(g)
    ts = []
    for _ in range(repeats):
        t = time.perf_counter()
        frame(g)
        ts.append(time.perf_counter() - t)
    return 1000 * float(np.median(ts))


def time_phong(setup, frame, w, h, repeats):
    gl.Context(w, h)
    setup(gl)
    return median_ms(frame, gl, repeats)


def time_mesa(setup, frame, w, h, repeats):
    if mesa_namespace()[0] is None:
        return None
    with mesa_context(w, h) as ns:
        setup(ns)
        return median_ms(frame, ns, repeats)


def immediate_us(g, n=20000):
    """Microseconds per glNormal3f + glVertex3f pair, in GL_TRIANGLES (drawn small)."""
    g.glBegin(g.GL_TRIANGLES)
    t = time.perf_counter()
    for i in range(n):
        g.glNormal3f(0.0, 0.0, 1.0)
        g.glVertex3f(1e-3 * (i % 3), 1e-3 * (i % 2), 0.0)
    g.glEnd()
    g.glFinish()
    return 1e6 * (time.perf_counter() - t) / n


def matrix_us(g, n=20000):
    """Microseconds per glPushMatrix + glTranslatef + glRotatef + glPopMatrix, the frame of
    every object in a classic program."""
    t = time.perf_counter()
    for _ in range(n):
        g.glPushMatrix()
        g.glTranslatef(1.0, 2.0, 3.0)
        g.glRotatef(30.0, 0.0, 1.0, 0.0)
        g.glPopMatrix()
    return 1e6 * (time.perf_counter() - t) / n


def classics_table(repeats: int) -> None:
    """The classic programs, phong.gl then Mesa, each frame timed (program + glFinish)."""
    classics = [(name, make()) for name, make in CLASSICS]
    ours = [time_phong(s, f, 640, 480, repeats) for _, (s, f) in classics]
    theirs = [time_mesa(s, f, 640, 480, repeats) for _, (s, f) in classics]
    print("| classic program (640x480) | phong.gl ms | Mesa ms | ratio |")
    print("|---|---|---|---|")
    for (name, _), a, b in zip(classics, ours, theirs, strict=True):
        ratio = f"{a / b:.2f}" if b else "-"
        print(f"| {name} | {a:.1f} | {b and f'{b:.1f}' or '-'} | {ratio} |")


def strip_draw_us(g, n=5000):
    """Microseconds per glDrawArrays(GL_TRIANGLE_STRIP) of 20 vertices from client arrays
    (a lit, smooth-shaded ribbon, the frame's glFinish included in the mean)."""
    x = np.repeat(np.linspace(-0.5, 0.5, 10, dtype=np.float32), 2)
    p = np.stack([x, np.tile(np.float32([-0.05, 0.05]), 10), np.zeros(20, np.float32)], 1)
    nrm = np.tile(np.float32([0.0, 0.0, 1.0]), (20, 1))
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glEnableClientState(g.GL_VERTEX_ARRAY)
    g.glEnableClientState(g.GL_NORMAL_ARRAY)
    g.glVertexPointer(3, g.GL_FLOAT, 0, p)
    g.glNormalPointer(g.GL_FLOAT, 0, nrm)
    t = time.perf_counter()
    for _ in range(n):
        g.glDrawArrays(g.GL_TRIANGLE_STRIP, 0, 20)
    g.glFinish()
    out = 1e6 * (time.perf_counter() - t) / n
    g.glDisableClientState(g.GL_VERTEX_ARRAY)
    g.glDisableClientState(g.GL_NORMAL_ARRAY)
    g.glDisable(g.GL_LIGHTING)
    return out


def material_us(g, n=20000):
    """Microseconds per glMaterialfv(GL_FRONT, GL_DIFFUSE) outside glBegin/glEnd."""
    t = time.perf_counter()
    for i in range(n):
        g.glMaterialfv(g.GL_FRONT, g.GL_DIFFUSE, (0.5, 0.1 * (i % 7), 0.2, 1.0))
    return 1e6 * (time.perf_counter() - t) / n


def color_material_us(g, n=20000):
    """Microseconds per glColor3f under GL_COLOR_MATERIAL, outside glBegin/glEnd."""
    g.glEnable(g.GL_COLOR_MATERIAL)
    t = time.perf_counter()
    for i in range(n):
        g.glColor3f(0.5, 0.1 * (i % 7), 0.2)
    out = 1e6 * (time.perf_counter() - t) / n
    g.glDisable(g.GL_COLOR_MATERIAL)
    return out


def sphere_us(g, n=500):
    """Microseconds per gluSphere(q, 0.5, 20, 16), lit (the frame's glFinish included)."""
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    q = g.gluNewQuadric()
    t = time.perf_counter()
    for _ in range(n):
        g.gluSphere(q, 0.01, 20, 16)
    g.glFinish()
    out = 1e6 * (time.perf_counter() - t) / n
    g.glDisable(g.GL_LIGHTING)
    return out


PER_CALL = (("glNormal3f + glVertex3f", immediate_us),
            ("glPushMatrix + glTranslatef + glRotatef + glPopMatrix", matrix_us),
            ("glDrawArrays of a 20-vertex lit strip", strip_draw_us),
            ("glMaterialfv", material_us),
            ("glColor3f under GL_COLOR_MATERIAL", color_material_us),
            ("gluSphere(q, r, 20, 16), lit", sphere_us))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--classics", action="store_true",
                    help="only the classic programs' table")
    ap.add_argument("--calls", action="store_true", help="only the single calls' timings")
    args = ap.parse_args()
    repeats = 3 if args.quick else 7
    ns, why = mesa_namespace()
    print(f"# {time.strftime('%Y-%m-%d')}, peer: {'Mesa llvmpipe' if ns else why}")
    if args.classics:
        return classics_table(repeats)
    if args.calls:
        return per_call_table(ns)
    rows = []
    for n_tri in (20_000, 1_000_000):
        arrays = sphere_arrays(n_tri)
        for w, h in ((512, 512), (1920, 1080)):
            for n_lights in (1, 8):
                for shading in ("flat", "smooth"):
                    rows.append((f"sphere {n_tri // 1000}k", arrays, w, h, n_lights, shading))
    if (MODELS / "stanford-bunny.obj").exists():
        b = bunny_arrays()
        rows += [("bunny 69k", b, 1920, 1080, 8, "smooth"), ("bunny 69k", b, 512, 512, 8,
                                                              "smooth")]
    programs = [make_program(a, w, h, n, s) for _, a, w, h, n, s in rows]
    ours = [time_phong(s, f, r[2], r[3], repeats) for (s, f), r in zip(programs, rows,
                                                                        strict=True)]
    theirs = [time_mesa(s, f, r[2], r[3], repeats) for (s, f), r in zip(programs, rows,
                                                                        strict=True)]
    print("| mesh | size | lights | shading | phong.gl ms | Mesa ms | ratio |")
    print("|---|---|---|---|---|---|---|")
    for (name, _, w, h, n, s), a, b in zip(rows, ours, theirs, strict=True):
        ratio = f"{a / b:.2f}" if b else "-"
        print(f"| {name} | {w}x{h} | {n} | {s} | {a:.1f} | {b and f'{b:.1f}' or '-'} | "
              f"{ratio} |")
    print()
    classics_table(repeats)
    print()
    per_call_table(ns)


def per_call_table(ns) -> None:
    """Single calls, phong.gl then PyOpenGL on Mesa (fastest of 3 runs each)."""
    for what, per_call in PER_CALL:
        gl.Context(64, 64)
        ours_us = min(per_call(gl) for _ in range(3))
        print(f"per {what}: phong.gl {ours_us:.2f} us", end="")
        if ns is not None:
            with mesa_context(64, 64):
                theirs_us = min(per_call(ns) for _ in range(3))
            print(f", PyOpenGL on Mesa {theirs_us:.2f} us, ratio {ours_us / theirs_us:.2f}")
        else:
            print()


if __name__ == "__main__":
    main()
