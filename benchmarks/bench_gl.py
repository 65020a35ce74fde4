"""phong.gl against Mesa llvmpipe: the same GL program, timed side by side in one run.

    python benchmarks/bench_gl.py [--quick]

Each row of the first table draws a mesh from client arrays (glDrawElements, GL_TRIANGLES)
with fixed-function lighting, then glFinish; the second table runs classic programs made
of many small draws (a height field of strips with GLU quadrics, immediate mode under
GL_COLOR_MATERIAL, quadrics with material changes). ms per frame is the median over
repeats, after a warm-up frame. Ratio = phong.gl / Mesa (below 1.0: phong.gl faster). Two
last lines time single calls: a glNormal3f/glVertex3f pair, and the push/translate/rotate/pop
that frames each object (fastest of 3 x 20000).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))

from gl.mesa import mesa_namespace  # noqa: E402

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


CLASSICS = [("height field: 63 strips + 2 quadrics", height_field_program),
            ("10k immediate calls, colour material", colour_material_program),
            ("20 quadrics, a material each", quadrics_program),
            ("500 line strips + grid + 200 points", lines_program),
            ("10 GLUT wire solids, width 2", wire_program)]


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
    ns, why = mesa_namespace()
    if ns is None:
        return None
    GL, osmesa = ns._GL, ns._osmesa
    ctx = osmesa.OSMesaCreateContextAttribs(
        [osmesa.OSMESA_FORMAT, GL.GL_RGBA, osmesa.OSMESA_DEPTH_BITS, 24,
         osmesa.OSMESA_PROFILE, osmesa.OSMESA_COMPAT_PROFILE, 0], None)
    buf = (GL.GLubyte * (w * h * 4))()
    osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, w, h)
    try:
        setup(ns)
        return median_ms(frame, ns, repeats)
    finally:
        osmesa.OSMesaDestroyContext(ctx)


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


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    repeats = 3 if args.quick else 7
    ns, why = mesa_namespace()
    print(f"# {time.strftime('%Y-%m-%d')}, peer: {'Mesa llvmpipe' if ns else why}")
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
    classics = [(name, make()) for name, make in CLASSICS]
    ours = [time_phong(s, f, 640, 480, repeats) for _, (s, f) in classics]
    theirs = [time_mesa(s, f, 640, 480, repeats) for _, (s, f) in classics]
    print("\n| classic program (640x480) | phong.gl ms | Mesa ms | ratio |")
    print("|---|---|---|---|")
    for (name, _), a, b in zip(classics, ours, theirs, strict=True):
        ratio = f"{a / b:.2f}" if b else "-"
        print(f"| {name} | {a:.1f} | {b and f'{b:.1f}' or '-'} | {ratio} |")
    print()
    for what, per_call in (("glNormal3f + glVertex3f", immediate_us),
                           ("glPushMatrix + glTranslatef + glRotatef + glPopMatrix",
                            matrix_us)):
        gl.Context(64, 64)
        ours_us = min(per_call(gl) for _ in range(3))
        print(f"per {what}: phong.gl {ours_us:.2f} us", end="")
        if ns is not None:
            GL, osmesa = ns._GL, ns._osmesa
            ctx = osmesa.OSMesaCreateContextAttribs(
                [osmesa.OSMESA_FORMAT, GL.GL_RGBA, osmesa.OSMESA_DEPTH_BITS, 24,
                 osmesa.OSMESA_PROFILE, osmesa.OSMESA_COMPAT_PROFILE, 0], None)
            buf = (GL.GLubyte * (64 * 64 * 4))()
            osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, 64, 64)
            theirs_us = min(per_call(ns) for _ in range(3))
            print(f", PyOpenGL on Mesa {theirs_us:.2f} us, ratio {ours_us / theirs_us:.2f}")
            osmesa.OSMesaDestroyContext(ctx)
        else:
            print()


if __name__ == "__main__":
    main()
