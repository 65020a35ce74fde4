"""Points, lines, stipples, bitmaps and glPolygonMode in phong.gl (phong.gl.lines,
phong.gl.api.pixels), against GL's rules and against Mesa's llvmpipe (through PyOpenGL and
OSMesa) pixel by pixel.

Lines and points have no interior, so the conformance suite's bar (pixels away from edges)
would not see them: here the covered pixels themselves are compared. The bar: at most 3
pixels of a program (plus 0.1% of its pixels) covered by one side and not the other, and on
the pixels both cover, every channel within 2/255 but on at most 0.5% of them. Those few are
where lines cross or overlap at equal depth (a wide strip's joints, a wire teapot's
crossings), whose winner llvmpipe's float rounding in its line set-up decides, and steep
colour ramps along perspective lines (4/255 at most, measured). Lines of different colours
drawn over one another exactly (a lit wire cube's shared edges) are left out: there the whole
edge is such a tie. Stippled strips are checked where they stay in view: one that leaves it
differs on about 1% of its pixels, where a clipped end's length rounds across a whole pixel
(the stipple counter advances by whole pixels).
"""

from __future__ import annotations

import math
import os

import numpy as np
import pytest
from gl.mesa import mesa_namespace, run_mesa, run_phong

from phong import gl

pytestmark = pytest.mark.nojit
W, H = 160, 120


def covered(rgb: np.ndarray) -> np.ndarray:
    return (rgb != rgb[0, 0]).any(axis=2)


def pixels(rgb: np.ndarray) -> set[tuple[int, int]]:
    """The covered pixels as (x, y) in GL's window coordinates (rows from the bottom)."""
    ys, xs = np.nonzero(covered(rgb))
    return set(zip(xs.tolist(), (rgb.shape[0] - 1 - ys).tolist(), strict=True))


def _ortho(g, w=W, h=H):
    g.glClearColor(0.0, 0.0, 0.0, 1.0)
    g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    g.glOrtho(0, w, 0, h, -1, 1)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()


def _perspective(g, lit=True):
    g.glClearColor(0.1, 0.1, 0.2, 1.0)
    g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
    g.glEnable(g.GL_DEPTH_TEST)
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    g.gluPerspective(45, W / H, 1, 20)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()
    g.glTranslatef(0, 0, -6)
    g.glRotatef(30, 1, 1, 0)
    if lit:
        g.glEnable(g.GL_LIGHTING)
        g.glEnable(g.GL_LIGHT0)
        g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (2, 3, 4, 0))


# -------------------------------------------------------------------- GL's rules, no Mesa
def draw(mode, vertices, width=1.0, size=1.0, shade=None, colors=None):
    gl.Context(W, H)
    _ortho(gl)
    gl.glLineWidth(width)
    gl.glPointSize(size)
    if shade is not None:
        gl.glShadeModel(shade)
    gl.glBegin(mode)
    for k, v in enumerate(vertices):
        if colors is not None:
            gl.glColor3f(*colors[k])
        gl.glVertex2f(*v)
    gl.glEnd()
    rgb, _ = run_phong_frame()
    return rgb


def run_phong_frame():
    from gl.mesa import read_back

    gl.glFinish()
    return read_back(gl, W, H)


def test_a_horizontal_line_is_one_row_from_its_start_to_before_its_end():
    rgb = draw(gl.GL_LINES, [(10.5, 20.3), (50.5, 20.3)])
    assert pixels(rgb) == {(x, 20) for x in range(10, 50)}


@pytest.mark.parametrize("width,rows", [(1, [20]), (2, [19, 20]), (3, [19, 20, 21]),
                                        (2.4, [19, 20]), (300, range(0, H))])
def test_a_wide_x_major_line_is_columns_of_its_width_in_whole_pixels(width, rows):
    """GL 2.1 §3.4.2: non-antialiased wide lines are columns of w fragments, w the width
    rounded (clamped to llvmpipe's range, 1..255)."""
    rgb = draw(gl.GL_LINES, [(10.5, 20.3), (50.5, 20.3)], width=width)
    got = pixels(rgb)
    assert {x for x, _ in got} == set(range(10, 50))
    assert {y for _, y in got} == set(rows)


def test_a_y_major_line_is_one_pixel_per_row():
    rgb = draw(gl.GL_LINES, [(30.2, 10.5), (36.2, 70.5)])
    got = pixels(rgb)
    assert sorted(y for _, y in got) == list(range(10, 70))
    for x, y in got:  # the pixel whose centre is nearest the line in its row
        assert abs(30.2 + (y + 0.5 - 10.5) * 6.0 / 60.0 - (x + 0.5)) <= 0.5


@pytest.mark.parametrize("size,expected", [
    (1, {(20, 30)}),
    (2, {(x, y) for x in (19, 20) for y in (29, 30)}),  # around the nearest corner (20, 30)
    (3, {(x, y) for x in (19, 20, 21) for y in (29, 30, 31)}),
    (2.4, {(x, y) for x in (19, 20) for y in (29, 30)})])
def test_points_are_squares_of_their_size(size, expected):
    """GL 2.1 §3.3.1: odd sizes centre on the pixel holding the point, even sizes on the
    nearest pixel corner; the size is rounded."""
    rgb = draw(gl.GL_POINTS, [(20.4, 30.3)], size=size)
    assert pixels(rgb) == expected


def test_a_line_loop_closes_and_a_strip_does_not():
    square = [(20.5, 20.5), (60.5, 20.5), (60.5, 60.5), (20.5, 60.5)]
    loop = pixels(draw(gl.GL_LINE_LOOP, square))
    strip = pixels(draw(gl.GL_LINE_STRIP, square))
    assert strip < loop
    assert {(20, y) for y in range(21, 60)} <= loop - strip  # the closing left edge


def test_smooth_lines_interpolate_and_flat_lines_take_the_second_vertex():
    ends = [(10.5, 40.5), (110.5, 40.5)]
    red_to_blue = [(1, 0, 0), (0, 0, 1)]
    smooth = draw(gl.GL_LINES, ends, colors=red_to_blue)
    row = smooth[H - 1 - 40, 10:110]
    assert row[0, 0] > 240 and row[-1, 2] > 240 and 100 < row[50, 0] < 155
    flat = draw(gl.GL_LINES, ends, colors=red_to_blue, shade=gl.GL_FLAT)
    assert (flat[H - 1 - 40, 10:110] == (0, 0, 255)).all()  # GL 2.1 table 2.12


def test_polygon_mode_draws_edges_not_diagonals_and_points_at_vertices():
    quad = [(20.5, 20.5), (100.5, 20.5), (100.5, 80.5), (20.5, 80.5)]
    gl.Context(W, H)
    _ortho(gl)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glBegin(gl.GL_QUADS)
    for v in quad:
        gl.glVertex2f(*v)
    gl.glEnd()
    edges = pixels(run_phong_frame()[0])
    assert (60, 50) not in edges and (60, 20) in edges and (20, 50) in edges
    assert all(x in (20, 100) or y in (20, 80) for x, y in edges)  # no diagonal
    assert gl.glGetIntegerv(gl.GL_POLYGON_MODE).tolist() == [gl.GL_LINE, gl.GL_LINE]
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_POINT)
    gl.glPointSize(3)
    gl.glBegin(gl.GL_QUADS)
    for v in quad:
        gl.glVertex2f(*v)
    gl.glEnd()
    dots = pixels(run_phong_frame()[0])
    assert len(dots) == 4 * 9 and (20, 20) in dots and (100, 80) in dots
    gl.glEnable(gl.GL_CULL_FACE)  # the front quad culled: nothing
    gl.glCullFace(gl.GL_FRONT)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glBegin(gl.GL_QUADS)
    for v in quad:
        gl.glVertex2f(*v)
    gl.glEnd()
    assert not pixels(run_phong_frame()[0])


def test_a_line_under_a_later_polygon_is_covered_by_it():
    """Points and lines wait to be made quadrilaterals; what is drawn after them still
    lands over them, in drawing order (culling off: the batches share their key)."""
    gl.Context(20, 20)
    _ortho(gl, 20, 20)
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glLineWidth(3.0)
    gl.glBegin(gl.GL_LINES)
    gl.glVertex2f(0.0, 10.0)
    gl.glVertex2f(20.0, 10.0)
    gl.glEnd()
    gl.glColor3f(0.0, 0.0, 1.0)
    gl.glRectf(5.0, 5.0, 15.0, 15.0)
    gl.glFinish()
    assert tuple(gl.current().color[10, 10, :3]) == (0, 0, 255)


def test_primitives_queued_together_draw_as_drawn_one_by_one():
    """Points and segments are made into quadrilaterals when the batch draws, many
    primitives at once: the picture is the one of drawing (flushing) each alone."""
    def scene(flush_each: bool):
        gl.Context(W, H)
        _ortho(gl)
        gl.glShadeModel(gl.GL_FLAT)
        for k in range(6):
            gl.glColor3f(k / 6.0, 1.0 - k / 6.0, 0.5)
            gl.glBegin(gl.GL_LINE_STRIP if k % 2 else gl.GL_LINES)
            for j in range(5):
                gl.glVertex2f(10.5 + 25 * j, 10.0 + 15 * k + (j % 2) * 7.3)
            gl.glEnd()
            if k == 3:
                gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
                gl.glRectf(100.0, 60.0, 150.0, 110.0)
                gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
                gl.glPointSize(3.0)
                gl.glRectf(20.0, 80.0, 60.0, 110.0)
                gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
            if flush_each:
                gl.glFlush()
        return run_phong_frame()[0]

    together = scene(False)
    assert (together != together[0, 0]).any(axis=2).sum() > 300
    assert np.array_equal(together, scene(True))


def test_line_state_is_kept_queried_and_saved_by_the_attribute_stack():
    gl.Context(8, 8)
    assert float(gl.glGetFloatv(gl.GL_LINE_WIDTH)) == 1.0
    gl.glLineWidth(4.5)
    gl.glPointSize(7.0)
    gl.glPushAttrib(gl.GL_LINE_BIT | gl.GL_POINT_BIT | gl.GL_POLYGON_BIT)
    gl.glLineWidth(2.0)
    gl.glPointSize(1.0)
    gl.glPolygonMode(gl.GL_BACK, gl.GL_POINT)
    gl.glPopAttrib()
    assert float(gl.glGetFloatv(gl.GL_LINE_WIDTH)) == 4.5
    assert float(gl.glGetFloatv(gl.GL_POINT_SIZE)) == 7.0
    assert gl.glGetIntegerv(gl.GL_POLYGON_MODE).tolist() == [gl.GL_FILL, gl.GL_FILL]
    gl.glLineWidth(0.0)
    assert gl.glGetError() == gl.GL_INVALID_VALUE
    gl.glLineWidth(float("nan"))
    assert gl.glGetError() == gl.GL_INVALID_VALUE


def test_lines_through_the_near_plane_are_clipped_not_lost():
    gl.Context(W, H)
    _perspective(gl, lit=False)
    gl.glLoadIdentity()
    gl.glBegin(gl.GL_LINES)
    gl.glVertex3f(-1.0, 0.0, -3.0)
    gl.glVertex3f(0.5, 0.0, 5.0)  # behind the eye
    gl.glEnd()
    assert len(pixels(run_phong_frame()[0])) > 20


def test_glut_text_draws_at_the_raster_position_and_advances():
    gl.Context(W, H)
    _ortho(gl)
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glRasterPos2i(10, 50)
    width = gl.glutBitmapWidth(gl.GLUT_BITMAP_9_BY_15, ord("H"))
    assert width == 9  # the fixed font's cell
    gl.glutBitmapCharacter(gl.GLUT_BITMAP_9_BY_15, ord("H"))
    assert gl.glGetFloatv(gl.GL_CURRENT_RASTER_POSITION)[0] == 10 + width
    gl.glutBitmapString(gl.GLUT_BITMAP_HELVETICA_18, "ij\nk")
    drawn = pixels(run_phong_frame()[0])
    assert {(x, y) for x, y in drawn if x < 19}  # the H
    assert {y for x, y in drawn if x >= 19} & set(range(20, 30))  # the second line, 23 lower
    assert gl.glutBitmapLength(gl.GLUT_BITMAP_HELVETICA_18, b"ij\nk") == max(
        gl.glutBitmapWidth(gl.GLUT_BITMAP_HELVETICA_18, ord("i"))
        + gl.glutBitmapWidth(gl.GLUT_BITMAP_HELVETICA_18, ord("j")),
        gl.glutBitmapWidth(gl.GLUT_BITMAP_HELVETICA_18, ord("k")))
    assert gl.glutBitmapHeight(gl.GLUT_BITMAP_HELVETICA_18) == 23
    with pytest.raises(gl.GLArgumentError, match="font"):
        gl.glutBitmapCharacter(12345, ord("a"))


def test_glut_stroke_text_draws_lines_and_moves_the_model_view():
    gl.Context(W, H)
    _ortho(gl)
    gl.glTranslatef(10, 40, 0)
    gl.glScalef(0.2, 0.2, 1.0)
    before = gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    gl.glutStrokeCharacter(gl.GLUT_STROKE_MONO_ROMAN, ord("A"))
    after = gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    assert after[3][0] - before[3][0] == pytest.approx(104.76 * 0.2, rel=1e-5)
    drawn = pixels(run_phong_frame()[0])
    assert len(drawn) > 20 and all(10 <= x <= 32 and 38 <= y <= 40 + 25 for x, y in drawn)
    assert gl.glutStrokeWidth(gl.GLUT_STROKE_MONO_ROMAN, ord("W")) == 105
    assert gl.glutStrokeHeight(gl.GLUT_STROKE_ROMAN) == pytest.approx(152.381)


# -------------------------------------------------------------------- against Mesa
def _random_lines(mode, width=1.0, size=1.0, shade=None, ortho=True):
    def program(g):
        if ortho:
            _ortho(g)
        else:
            _perspective(g, lit=False)
            g.glLoadIdentity()
            g.glTranslatef(0, 0, -3)
        g.glLineWidth(width)
        g.glPointSize(size)
        if shade is not None:
            g.glShadeModel(getattr(g, shade))
        rng = np.random.default_rng(3)
        g.glBegin(getattr(g, mode))
        for i in range(60):
            if ortho:
                x, y = rng.uniform(-10, 170), rng.uniform(-10, 130)
                if i % 5 == 0:  # on pixel corners and centres, where the rules decide
                    x, y = round(x), round(y)
                if i % 7 == 0:
                    x, y = round(x) + 0.5, round(y) + 0.5
                z = rng.uniform(-0.9, 0.9)
            else:
                x, y, z = rng.uniform(-1.5, 1.5), rng.uniform(-1.2, 1.2), rng.uniform(-2, 2)
            g.glColor3f(*rng.uniform(0, 1, 3))
            g.glVertex3f(x, y, z)
        g.glEnd()
    return program


def sphere_lines(g):
    _perspective(g)
    g.glPolygonMode(g.GL_FRONT_AND_BACK, g.GL_LINE)
    g.gluSphere(g.gluNewQuadric(), 1.5, 16, 10)


def torus_points(g):
    _perspective(g)
    g.glPolygonMode(g.GL_FRONT_AND_BACK, g.GL_POINT)
    g.glPointSize(3)
    g.glutSolidTorus(0.5, 1.2, 12, 16)


def two_sided_back_lines(g):
    _perspective(g)
    g.glLightModeli(g.GL_LIGHT_MODEL_TWO_SIDE, 1)
    g.glMaterialfv(g.GL_BACK, g.GL_DIFFUSE, (0.9, 0.2, 0.2, 1))
    g.glPolygonMode(g.GL_BACK, g.GL_LINE)
    g.gluCylinder(g.gluNewQuadric(), 1, 1, 2, 12, 4)


def hidden_lines(g):
    """The classic hidden-line removal: filled, pushed back by glPolygonOffset, then lines."""
    _perspective(g, lit=False)
    g.glEnable(g.GL_POLYGON_OFFSET_FILL)
    g.glPolygonOffset(1, 1)
    g.glColor3f(0, 0, 0)
    g.glutSolidTeapot(1.2)
    g.glDisable(g.GL_POLYGON_OFFSET_FILL)
    g.glColor3f(1, 1, 0)
    g.glPolygonMode(g.GL_FRONT_AND_BACK, g.GL_LINE)
    g.glutSolidTeapot(1.2)


def offset_lines(g):
    """Lines pulled forward by GL_POLYGON_OFFSET_LINE (a sphere's degenerate pole triangles
    too: Mesa's draw module gives them an infinite slope)."""
    _perspective(g, lit=False)
    g.glColor3f(0.3, 0.3, 0.3)
    g.glutSolidSphere(1.4, 20, 14)
    g.glEnable(g.GL_POLYGON_OFFSET_LINE)
    g.glPolygonOffset(-1, -1)
    g.glColor3f(1, 1, 1)
    g.glPolygonMode(g.GL_FRONT_AND_BACK, g.GL_LINE)
    g.glutSolidSphere(1.4, 20, 14)


def wire_solids(g):
    _perspective(g)
    g.glLineWidth(2)
    g.glutWireTeapot(1.0)
    g.glTranslatef(1.5, 0, 0)
    g.glutWireSphere(0.5, 10, 8)
    g.glTranslatef(-3, 0, 0)
    g.glutWireTorus(0.2, 0.6, 8, 12)
    g.glDisable(g.GL_LIGHTING)
    g.glTranslatef(0, -1.2, 0)
    g.glutWireCube(0.6)  # unlit: its faces' shared edges are one colour
    g.glTranslatef(3, 0, 0)
    g.glutWireCone(0.4, 0.8, 10, 3)


def glu_draw_styles(g):
    _perspective(g)
    q = g.gluNewQuadric()
    g.gluQuadricDrawStyle(q, g.GLU_LINE)
    g.gluSphere(q, 1, 12, 8)
    g.glTranslatef(1.5, 0, 0)
    g.gluQuadricDrawStyle(q, g.GLU_SILHOUETTE)
    g.gluDisk(q, 0.2, 0.6, 10, 3)
    g.glTranslatef(-3, 0, 0)
    g.gluQuadricDrawStyle(q, g.GLU_POINT)
    g.glPointSize(2)
    g.gluCylinder(q, 0.5, 0.2, 1, 10, 4)


def flat_polygon_edges(g):
    _perspective(g)
    g.glShadeModel(g.GL_FLAT)
    g.glPolygonMode(g.GL_FRONT_AND_BACK, g.GL_LINE)
    g.glBegin(g.GL_QUAD_STRIP)
    for i in range(8):
        g.glColor3f(i / 8, 1 - i / 8, 0.5)
        g.glNormal3f(0, 0, 1)
        g.glVertex3f(-2 + i * 0.5, -1, 0)
        g.glVertex3f(-2 + i * 0.5, 1, 0.3)
    g.glEnd()
    g.glBegin(g.GL_POLYGON)
    for k in range(7):
        g.glVertex3f(math.cos(k) * 0.7, math.sin(k) * 0.7 - 1.5, 0.5)
    g.glEnd()


def bitmaps(g):
    """glBitmap at glRasterPos and glWindowPos positions: the raster colour (lit, too), the
    origin and the move, GL_UNPACK_ALIGNMENT's row padding, the depth test, and a raster
    position outside the view volume (nothing drawn)."""
    _ortho(g)
    g.glEnable(g.GL_DEPTH_TEST)
    g.glColor3f(1.0, 0.5, 0.25)
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
    pattern = bytes((k * 37 + 11) % 256 for k in range(30))  # 10 rows of 3 bytes
    for x, y in [(10.3, 10.7), (40.5, 20.5), (70.9, 30.1)]:
        g.glRasterPos2f(x, y)
        g.glBitmap(20, 10, 2.5, 1.5, 25.0, 3.0, pattern)
        g.glBitmap(20, 10, 0, 0, 0, 0, pattern)  # where the first moved it
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 4)
    g.glColor3f(0.2, 0.9, 0.9)
    g.glWindowPos2i(100, 80)
    g.glBitmap(13, 7, 0, 0, 0, 0, bytes((k * 53 + 5) % 256 for k in range(28)))
    g.glRasterPos3f(10.0, 60.0, 5.0)  # outside the view volume: invalid, nothing drawn
    g.glBitmap(20, 10, 0, 0, 0, 0, pattern)
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glMaterialfv(g.GL_FRONT, g.GL_DIFFUSE, (0.9, 0.3, 0.6, 1.0))
    g.glRasterPos3f(120.0, 10.0, 0.5)
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)  # (under 4, its rows would read past the data)
    g.glBitmap(20, 10, 0, 0, 0, 0, pattern)


def draw_pixels(g):
    """glDrawPixels: RGB bytes under alignment 1, RGBA floats with a row length and skips,
    LUMINANCE, zoomed (2, 3) and mirrored (-1, 1), behind and in front of a quad (the depth
    test), and at an invalid raster position (nothing)."""
    _ortho(g)
    g.glEnable(g.GL_DEPTH_TEST)
    g.glColor3f(0.2, 0.3, 0.9)
    g.glBegin(g.GL_QUADS)
    for x, y in [(60, 60), (150, 60), (150, 110), (60, 110)]:
        g.glVertex3f(x, y, 0.0)
    g.glEnd()
    rng = np.random.default_rng(7)
    rgb = rng.integers(0, 256, (9, 13, 3), dtype=np.uint8)
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
    g.glRasterPos2f(10.3, 12.7)
    g.glDrawPixels(13, 9, g.GL_RGB, g.GL_UNSIGNED_BYTE, rgb.tobytes())
    rgba = rng.uniform(-0.2, 1.2, (10, 16, 4)).astype(np.float32)
    g.glPixelStorei(g.GL_UNPACK_ROW_LENGTH, 16)
    g.glPixelStorei(g.GL_UNPACK_SKIP_PIXELS, 3)
    g.glPixelStorei(g.GL_UNPACK_SKIP_ROWS, 2)
    g.glRasterPos3f(40.0, 10.0, -0.5)  # in front of the quad (depth 0.25 < 0.5)
    g.glDrawPixels(11, 7, g.GL_RGBA, g.GL_FLOAT, rgba.tobytes())
    g.glPixelStorei(g.GL_UNPACK_ROW_LENGTH, 0)
    g.glPixelStorei(g.GL_UNPACK_SKIP_PIXELS, 0)
    g.glPixelStorei(g.GL_UNPACK_SKIP_ROWS, 0)
    lum = rng.integers(0, 256, (6, 8), dtype=np.uint8)
    g.glPixelZoom(2.0, 3.0)
    g.glRasterPos3f(70.5, 70.2, 0.5)  # behind the quad: hidden
    g.glDrawPixels(8, 6, g.GL_LUMINANCE, g.GL_UNSIGNED_BYTE, lum.tobytes())
    g.glRasterPos3f(100.5, 20.2, -0.5)
    g.glDrawPixels(8, 6, g.GL_LUMINANCE, g.GL_UNSIGNED_BYTE, lum.tobytes())
    g.glPixelZoom(-1.0, 1.0)
    g.glRasterPos2f(150.0, 40.0)
    g.glDrawPixels(8, 6, g.GL_LUMINANCE, g.GL_UNSIGNED_BYTE, lum.tobytes())
    g.glPixelZoom(1.0, 1.0)
    g.glRasterPos3f(10.0, 100.0, 3.0)  # invalid
    g.glDrawPixels(13, 9, g.GL_RGB, g.GL_UNSIGNED_BYTE, rgb.tobytes())


def copy_pixels(g):
    """glCopyPixels: rectangles of a drawn scene copied, zoomed and flipped, through the
    depth test."""
    draw_pixels(g)
    g.glPixelZoom(1.0, 1.0)
    g.glRasterPos3f(60.0, 5.0, -0.9)
    g.glCopyPixels(8, 10, 30, 20, g.GL_COLOR)
    g.glPixelZoom(2.0, -1.0)
    g.glRasterPos3f(100.0, 118.0, -0.9)
    g.glCopyPixels(5, 5, 20, 12, g.GL_COLOR)
    g.glPixelZoom(1.0, 1.0)
    g.glRasterPos3f(5.0, 60.0, 0.9)  # behind the quad where they meet
    g.glCopyPixels(30, 0, 40, 40, g.GL_COLOR)


def _stippled(mode, factor, pattern, lo, hi, seed=5):
    """glLineStipple on a strip or pairs of random points from lo to hi (window pixels)."""
    def program(g):
        _ortho(g)
        g.glEnable(g.GL_LINE_STIPPLE)
        g.glLineStipple(factor, pattern)
        rng = np.random.default_rng(seed)
        g.glBegin(getattr(g, mode))
        for _ in range(30):
            g.glColor3f(*rng.uniform(0.2, 1.0, 3))
            g.glVertex2f(rng.uniform(lo, hi), rng.uniform(lo, hi * 0.75))
        g.glEnd()
    return program


def stippled_perspective(g):
    """A stippled strip in perspective: the runs' ends in place, their colours linear in
    screen space as Mesa's stipple stage makes them."""
    _random_lines("GL_LINE_STRIP", ortho=False)(g)  # the same points, first without...
    g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
    g.glEnable(g.GL_LINE_STIPPLE)
    g.glLineStipple(4, 0x0101)
    _random_lines("GL_LINE_STRIP", ortho=False)(g)


MESA_PROGRAMS = {
    "lines": _random_lines("GL_LINES"),
    "lines_width_2": _random_lines("GL_LINES", width=2),
    "lines_width_3": _random_lines("GL_LINES", width=3),
    "lines_flat": _random_lines("GL_LINES", shade="GL_FLAT"),
    "lines_perspective": _random_lines("GL_LINES", ortho=False),
    "line_loop": _random_lines("GL_LINE_LOOP"),
    "line_strip_width_4": _random_lines("GL_LINE_STRIP", width=4),
    "points": _random_lines("GL_POINTS"),
    "points_2": _random_lines("GL_POINTS", size=2),
    "points_3": _random_lines("GL_POINTS", size=3),
    "points_4": _random_lines("GL_POINTS", size=4),
    "points_2_5": _random_lines("GL_POINTS", size=2.5),
    "sphere_lines": sphere_lines,
    "torus_points": torus_points,
    "two_sided_back_lines": two_sided_back_lines,
    "hidden_lines": hidden_lines,
    "offset_lines": offset_lines,
    "wire_solids": wire_solids,
    "glu_draw_styles": glu_draw_styles,
    "flat_polygon_edges": flat_polygon_edges,
    "bitmaps": bitmaps,
    "stipple_strip": _stippled("GL_LINE_STRIP", 1, 0x0F0F, 5, 155),
    "stipple_strip_factor_3": _stippled("GL_LINE_STRIP", 3, 0xAAAA, 5, 155),
    "stipple_pairs_clipped": _stippled("GL_LINES", 2, 0x33FF, -40, 200),
    "stipple_perspective": stippled_perspective,
    "draw_pixels": draw_pixels,
    "copy_pixels": copy_pixels,
}


def _require_mesa():
    ns, why = mesa_namespace()
    if ns is None:
        if os.environ.get("CI") == "true":
            pytest.fail(f"CI needs real OpenGL: {why}")
        pytest.skip(why)


@pytest.mark.parametrize("name", list(MESA_PROGRAMS))
def test_lines_and_points_match_mesa(name):
    _require_mesa()
    program = MESA_PROGRAMS[name]
    expected, _ = run_mesa(program, W, H)
    actual, _ = run_phong(program, W, H)
    ce, ca = covered(expected), covered(actual)
    only = int((ce ^ ca).sum())
    both = ce & ca
    diff = np.abs(expected.astype(int) - actual.astype(int)).max(axis=2)[both]
    over = int((diff > 2).sum())
    print(f"\n{name}: Mesa {ce.sum()} px, phong {ca.sum()} px, {only} on one side only, "
          f"worst colour difference {diff.max() if diff.size else 0}/255, {over} over 2/255")
    assert ce.sum() > 20
    assert only <= 3 + 0.001 * ce.sum(), f"{name}: {only} pixels covered by one side only"
    assert over <= 0.005 * both.sum(), f"{name}: {over} pixels differ by more than 2/255"
