"""Small draws are transformed and lit when their batch draws, many at once
(`Context._defer`, `draw.vertex_jobs`), and glColor's colour-material tracking is applied
when the material is next read (`Context.material`). Neither may change a pixel or a query:
every conformance program draws the same image, bit for bit, with deferral off; a frame of
small draws that change materials, lights, matrices and lighting between them matches Mesa;
client memory changed after a draw does not reach it.
"""

from __future__ import annotations

import numpy as np
import pytest
from gl.mesa import edge_mask, mesa_namespace, run_mesa, run_phong
from gl.programs import PROGRAMS, setup_view

from phong import gl
from phong.gl import context as gl_context
from phong.gl import draw


def _undeferred(monkeypatch) -> None:
    monkeypatch.setattr(gl_context, "DEFER_BELOW", 0)


def mixed_small_draws(g):
    """Forty glDrawElements strips and glBegin/glEnd blocks in one frame, with a material,
    a light position, the modelview, GL_LIGHTING, GL_COLOR_MATERIAL, GL_NORMALIZE under a
    scale, two-sided lighting and line strips changing between them."""
    setup_view(g, eye=(0.0, 1.0, 5.0), width=240, height=180)
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glEnable(g.GL_LIGHT1)
    g.glLightfv(g.GL_LIGHT1, g.GL_DIFFUSE, (0.3, 0.3, 0.6, 1.0))
    g.glLightfv(g.GL_LIGHT1, g.GL_POSITION, (-2.0, 1.0, 1.0, 1.0))
    n = 12
    x = np.linspace(-0.48, 0.48, n)
    gx, gz = np.meshgrid(x, x)
    p = np.stack([gx, 0.1 * np.sin(6 * gx) * np.cos(6 * gz), gz], -1).reshape(-1, 3)
    p = p.astype(np.float32)
    nrm = np.tile(np.float32([0.0, 1.0, 0.0]), (n * n, 1))
    col = np.linspace(0.2, 1.0, n * n * 3, dtype=np.float32).reshape(-1, 3)
    g.glEnableClientState(g.GL_VERTEX_ARRAY)
    g.glEnableClientState(g.GL_NORMAL_ARRAY)
    g.glVertexPointer(3, g.GL_FLOAT, 0, p)
    g.glNormalPointer(g.GL_FLOAT, 0, nrm)
    g.glColorPointer(3, g.GL_FLOAT, 0, col)
    for k in range(20):
        g.glPushMatrix()
        g.glTranslatef((k % 5) - 2.0, (k // 5) * 0.8 - 1.2, 0.0)
        g.glRotatef(25.0 * k, 1.0, 0.0, 0.0)
        g.glMaterialfv(g.GL_FRONT_AND_BACK, g.GL_DIFFUSE,
                       (0.2 + 0.04 * k, 0.8 - 0.03 * k, 0.5, 1.0))
        g.glMaterialfv(g.GL_FRONT, g.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
        g.glMaterialf(g.GL_FRONT, g.GL_SHININESS, 10.0 + k)
        if k % 4 == 1:
            g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (np.cos(k), 2.0, np.sin(k), 1.0))
        if k % 5 == 2:
            g.glEnable(g.GL_COLOR_MATERIAL)
            g.glEnableClientState(g.GL_COLOR_ARRAY)
        if k % 7 == 3:
            g.glScalef(1.5, 1.5, 1.5)
            g.glEnable(g.GL_NORMALIZE)
        if k in (10, 14):
            g.glLightModeli(g.GL_LIGHT_MODEL_TWO_SIDE, k == 10)
        if k % 6 == 5:
            g.glDisable(g.GL_LIGHTING)
        for r in range(n - 1):
            idx = np.stack([np.arange(n) + r * n, np.arange(n) + (r + 1) * n], 1)
            idx = idx.reshape(-1).astype(np.uint32)
            g.glDrawElements(g.GL_TRIANGLE_STRIP, idx.size, g.GL_UNSIGNED_INT, idx)
        g.glBegin(g.GL_TRIANGLES)
        g.glColor3f(1.0, 0.5 * (k % 2), 0.2)
        g.glNormal3f(0.0, 0.0, 1.0)
        g.glVertex3f(-0.3, 0.3, 0.2)
        g.glVertex3f(0.3, 0.3, 0.2)
        g.glMaterialfv(g.GL_FRONT, g.GL_EMISSION, (0.1 * (k % 3), 0.0, 0.0, 1.0))
        g.glVertex3f(0.0, 0.6, 0.2)
        g.glEnd()
        g.glBegin(g.GL_LINE_STRIP)
        for j in range(6):
            g.glVertex3f(-0.4 + 0.16 * j, -0.35 + 0.05 * (j % 2), 0.25)
        g.glEnd()
        g.glEnable(g.GL_LIGHTING)
        g.glDisable(g.GL_NORMALIZE)
        g.glDisable(g.GL_COLOR_MATERIAL)
        g.glDisableClientState(g.GL_COLOR_ARRAY)
        g.glMaterialfv(g.GL_FRONT, g.GL_EMISSION, (0.0, 0.0, 0.0, 1.0))
        g.glPopMatrix()
    g.glDisableClientState(g.GL_VERTEX_ARRAY)
    g.glDisableClientState(g.GL_NORMAL_ARRAY)


CASES = {**{name: entry for name, entry in PROGRAMS.items()},
         "mixed_small_draws": (mixed_small_draws, 240, 180)}


@pytest.mark.parametrize("name", list(CASES))
def test_deferral_changes_no_pixel(name, monkeypatch):
    fn, w, h = CASES[name]
    rgb, depth = run_phong(fn, w, h)
    _undeferred(monkeypatch)
    rgb_now, depth_now = run_phong(fn, w, h)
    assert np.array_equal(rgb, rgb_now), f"{name}: deferred draws changed the image"
    assert np.array_equal(depth, depth_now)


def test_mixed_small_draws_match_mesa(monkeypatch):
    ns, why = mesa_namespace()
    if ns is None:
        pytest.skip(why)
    runs = []

    def spy(light, jobs):
        runs.append(len({(id(j.front), id(j.xf)) for j in jobs}))
        return vertex_jobs(light, jobs)

    vertex_jobs = draw.vertex_jobs
    monkeypatch.setattr(draw, "vertex_jobs", spy)
    expected, depth_e = run_mesa(mixed_small_draws, 240, 180)
    actual, depth_a = run_phong(mixed_small_draws, 240, 180)
    assert max(runs) >= 4  # draws of several materials and matrices lit together
    diff = np.abs(expected.astype(np.int16) - actual.astype(np.int16)).max(axis=2)
    interior = diff[~edge_mask(depth_e, depth_a)]
    assert (depth_e < 1.0).mean() > 0.2  # the frame draws
    assert interior.max() <= 2, f"worst interior difference {interior.max()}/255"
    assert (diff > 2).mean() <= 0.005


@pytest.mark.parametrize("call", ["glDrawArrays", "glDrawElements"])
def test_client_memory_changed_after_a_draw_does_not_reach_it(call):
    """GL reads client arrays at the draw: a triangle drawn, its array then moved in place
    and drawn again, shows twice, as two arrays would draw it."""
    tri = np.float32([[-0.9, -0.5, 0.0], [-0.1, -0.5, 0.0], [-0.5, 0.4, 0.0]])

    def draw(g, arrays):
        g.glEnableClientState(g.GL_VERTEX_ARRAY)
        for a, moved in arrays:
            g.glVertexPointer(3, g.GL_FLOAT, 0, a)
            if call == "glDrawArrays":
                g.glDrawArrays(g.GL_TRIANGLES, 0, 3)
            else:
                g.glDrawElements(g.GL_TRIANGLES, 3, g.GL_UNSIGNED_INT,
                                 np.uint32([0, 1, 2]))
            a += moved  # in place, after the draw and before the frame is drawn

    def reused(g):
        a = tri.copy()
        draw(g, [(a, np.float32([1.0, 0.0, 0.0])), (a, np.float32([0.0, 0.0, 0.0]))])

    def separate(g):
        draw(g, [(tri.copy(), np.float32(0.0)), (tri + np.float32([1.0, 0.0, 0.0]),
                                                 np.float32(0.0))])

    rgb, _ = run_phong(reused, 64, 48)
    expected, _ = run_phong(separate, 64, 48)
    assert (expected > 0).any(axis=2).mean() > 0.1
    assert np.array_equal(rgb, expected)


def test_colour_material_tracks_the_last_colour_when_read():
    """GL 2.1 §2.14.3: under GL_COLOR_MATERIAL every glColor sets the tracked material
    colours; glColorMaterial applies the current colour to its new colours at once."""
    gl.Context(8, 8)
    gl.glEnable(gl.GL_COLOR_MATERIAL)  # GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glColor3f(0.0, 1.0, 0.0)
    assert np.allclose(gl.glGetMaterialfv(gl.GL_BACK, gl.GL_AMBIENT), (0, 1, 0, 1))
    gl.glColor4f(0.0, 0.0, 1.0, 0.5)
    gl.glColorMaterial(gl.GL_FRONT, gl.GL_SPECULAR)
    gl.glColor3f(0.3, 0.3, 0.3)
    assert np.allclose(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE), (0, 0, 1, 0.5))
    assert np.allclose(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR), (0.3, 0.3, 0.3, 1))
    assert np.allclose(gl.glGetMaterialfv(gl.GL_BACK, gl.GL_SPECULAR), (0, 0, 0, 1))
    gl.glColor3f(0.9, 0.8, 0.7)
    gl.glDisable(gl.GL_COLOR_MATERIAL)  # tracking stops; what it set stays
    gl.glColor3f(0.1, 0.1, 0.1)
    assert np.allclose(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR), (0.9, 0.8, 0.7, 1))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
    assert np.allclose(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR), (0.5, 0.5, 0.5, 1))


def test_colour_material_tracking_is_saved_by_push_attrib():
    gl.Context(8, 8)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColor3f(0.2, 0.4, 0.6)
    gl.glPushAttrib(gl.GL_LIGHTING_BIT)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glPopAttrib()
    assert np.allclose(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE), (0.2, 0.4, 0.6, 1))


def _list_program(g, block_material: bool):
    """Two lists of one glBegin/glEnd block each, with a glNormal, glColor and glTexCoord
    per vertex (and, for block_material, a glMaterialfv between the vertices), called under
    GL_COLOR_MATERIAL at three places; returns what is current after each call."""
    setup_view(g)
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glEnable(g.GL_COLOR_MATERIAL)
    name = g.glGenLists(1)
    g.glNewList(name, g.GL_COMPILE)
    g.glNormal3f(0.0, 1.0, 0.0)  # before the block: replayed as it is
    g.glBegin(g.GL_TRIANGLES)
    for k, (x, y) in enumerate(((-0.5, -0.5), (0.5, -0.5), (0.0, 0.5))):
        g.glColor3f(0.2 + 0.3 * k, 0.8 - 0.3 * k, 0.5)
        g.glNormal3f(0.1 * k, 0.2, 1.0)
        g.glTexCoord2f(0.5 * k, 1.0 - 0.5 * k)
        if block_material and k == 1:
            g.glMaterialfv(g.GL_FRONT, g.GL_SPECULAR, (0.6, 0.5, 0.4, 1.0))
        g.glVertex3f(x, y, 0.0)
    g.glEnd()
    g.glEndList()
    seen = []
    for k in range(3):
        g.glColor3f(0.9, 0.1, 0.1)
        g.glNormal3f(0.0, 0.0, -1.0)
        g.glPushMatrix()
        g.glTranslatef(k - 1.0, 0.0, 0.0)
        g.glCallList(name)
        g.glPopMatrix()
        seen.append([np.asarray(g.glGetFloatv(p), dtype=np.float64).reshape(-1)
                     for p in (g.GL_CURRENT_COLOR, g.GL_CURRENT_NORMAL,
                               g.GL_CURRENT_TEXTURE_COORDS)] +
                    [np.asarray(g.glGetMaterialfv(g.GL_FRONT, p), dtype=np.float64)
                     for p in (g.GL_DIFFUSE, g.GL_SPECULAR)])
    return seen


@pytest.mark.parametrize("block_material", [False, True])
def test_a_called_lists_block_leaves_the_attributes_mesa_leaves(block_material):
    """A compiled block's per-vertex glColor/glNormal/glTexCoord calls are replayed as one
    setting of what they leave current (`geometry._collapse_attributes`): after each
    glCallList the current colour, normal, texture coordinates and the tracked material are
    Mesa's, and so is the image."""
    ns, why = mesa_namespace()
    if ns is None:
        pytest.skip(why)
    seen = {}

    def record(key):
        def program(g):
            seen[key] = _list_program(g, block_material)
        return program

    expected, depth_e = run_mesa(record("mesa"), 160, 120)
    actual, depth_a = run_phong(record("phong"), 160, 120)
    for a, b in zip(seen["phong"], seen["mesa"], strict=True):
        for x, y in zip(a, b, strict=True):
            assert np.allclose(x, y, atol=1e-6), (x, y)
    if not block_material:  # the image of that case: the xfail test below
        _same_image(expected, depth_e, actual, depth_a)


def _same_image(expected, depth_e, actual, depth_a) -> None:
    diff = np.abs(expected.astype(np.int16) - actual.astype(np.int16)).max(axis=2)
    assert (depth_e < 1.0).mean() > 0.05
    assert diff[~edge_mask(depth_e, depth_a)].max() <= 2


def _material_block_program(order: int, colour_material: bool):
    """A list of one lit triangle whose glMaterialfv(GL_SPECULAR) comes before vertex
    `order`, called three times with another specular current each time."""
    def program(g):
        setup_view(g)
        g.glEnable(g.GL_LIGHTING)
        g.glEnable(g.GL_LIGHT0)
        if colour_material:
            g.glEnable(g.GL_COLOR_MATERIAL)
        g.glMaterialf(g.GL_FRONT, g.GL_SHININESS, 5.0)
        name = g.glGenLists(1)
        g.glNewList(name, g.GL_COMPILE)
        g.glBegin(g.GL_TRIANGLES)
        for k, (x, y) in enumerate(((-1.5, -1.5), (1.5, -1.5), (0.0, 1.5))):
            g.glNormal3f(0.0, 0.0, 1.0)
            g.glColor3f(0.3 * k, 0.5, 0.2)
            if k == order:
                g.glMaterialfv(g.GL_FRONT, g.GL_SPECULAR, (1.0, 0.0, 0.0, 1.0))
            g.glVertex3f(x, y, 0.0)
        g.glEnd()
        g.glEndList()
        for i in range(3):
            g.glMaterialfv(g.GL_FRONT, g.GL_SPECULAR, (0.0, 0.2 * i, 0.0, 1.0))
            g.glPushMatrix()
            g.glTranslatef(0.3 * i, 0.0, -0.5 * i)
            g.glCallList(name)
            g.glPopMatrix()
    return program


@pytest.mark.parametrize("colour_material", [False, True])
@pytest.mark.parametrize("order", [0, 1, 2])
def test_a_material_changed_inside_a_compiled_block_draws_as_mesa(order, colour_material):
    """glMaterial between the vertices of a compiled block: the vertices before it take the
    material current when the list is called, those from it on the new one (as immediate
    mode and Mesa's replay do; it once applied to the whole block)."""
    ns, why = mesa_namespace()
    if ns is None:
        pytest.skip(why)
    fn = _material_block_program(order, colour_material)
    expected, depth_e = run_mesa(fn, 160, 120)
    actual, depth_a = run_phong(fn, 160, 120)
    _same_image(expected, depth_e, actual, depth_a)
    expected, depth_e = run_mesa(lambda g: _list_program(g, True), 160, 120)
    actual, depth_a = run_phong(lambda g: _list_program(g, True), 160, 120)
    _same_image(expected, depth_e, actual, depth_a)


def _state_program(g):
    """Compiled blocks with a glMaterial error, an empty block, a glCallList of a material
    between vertices; returns the errors and the state queried on the way."""
    setup_view(g, width=96, height=72)
    g.glViewport(0, 0, 96, 72)
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (1.0, 2.0, 3.0, 1.0))
    seen = []
    first = g.glGenLists(4)
    g.glNewList(first, g.GL_COMPILE)  # an error in a block: reported at the call, not here
    g.glBegin(g.GL_TRIANGLES)
    g.glNormal3f(0.0, 0.0, 1.0)
    g.glVertex3f(-0.5, -0.5, 0.0)
    g.glMaterialf(g.GL_FRONT, g.GL_SHININESS, 500.0)
    g.glVertex3f(0.5, -0.5, 0.0)
    g.glVertex3f(0.0, 0.5, 0.0)
    g.glEnd()
    g.glEndList()
    seen.append(g.glGetError())
    g.glCallList(first)
    seen.append(g.glGetError())
    g.glNewList(first + 1, g.GL_COMPILE)  # an empty block changes nothing when compiled
    g.glBegin(g.GL_TRIANGLES)
    g.glMaterialfv(g.GL_FRONT, g.GL_DIFFUSE, (1.0, 0.0, 0.0, 1.0))
    g.glColor3f(0.0, 1.0, 0.0)
    g.glEnd()
    g.glEndList()
    seen.append(np.asarray(g.glGetMaterialfv(g.GL_FRONT, g.GL_DIFFUSE), np.float64))
    seen.append(np.asarray(g.glGetFloatv(g.GL_CURRENT_COLOR), np.float64).reshape(-1))
    g.glNewList(first + 2, g.GL_COMPILE)  # a material reached through a list, mid-block
    g.glMaterialfv(g.GL_FRONT, g.GL_DIFFUSE, (0.9, 0.2, 0.2, 1.0))
    g.glEndList()
    g.glNewList(first + 3, g.GL_COMPILE)
    g.glBegin(g.GL_TRIANGLES)
    g.glNormal3f(0.0, 0.0, 1.0)
    g.glVertex3f(-1.5, -1.0, 0.0)
    g.glVertex3f(1.5, -1.0, 0.0)
    g.glCallList(first + 2)
    g.glVertex3f(0.0, 1.5, 0.0)
    g.glEnd()
    g.glEndList()
    g.glMaterialfv(g.GL_FRONT, g.GL_DIFFUSE, (0.2, 0.2, 0.9, 1.0))
    g.glCallList(first + 3)
    seen.append(np.asarray(g.glGetMaterialfv(g.GL_FRONT, g.GL_DIFFUSE), np.float64))
    return seen


def test_compiled_blocks_errors_empty_blocks_and_nested_materials_as_mesa():
    ns, why = mesa_namespace()
    if ns is None:
        pytest.skip(why)
    seen = {}
    expected, depth_e = run_mesa(lambda g: seen.setdefault("mesa", _state_program(g)), 96, 72)
    actual, depth_a = run_phong(lambda g: seen.setdefault("phong", _state_program(g)), 96, 72)
    for a, b in zip(seen["phong"], seen["mesa"], strict=True):
        assert np.allclose(a, b, atol=1e-6), (seen["phong"], seen["mesa"])
    _same_image(expected, depth_e, actual, depth_a)


def test_a_glmaterial_error_in_a_compiled_block_raises_only_when_called():
    gl.Context(8, 8, strict=True)
    name = gl.glGenLists(1)
    gl.glNewList(name, gl.GL_COMPILE)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 500.0)
    gl.glVertex3f(0.0, 0.0, 0.0)
    gl.glEnd()
    gl.glEndList()
    with pytest.raises(gl_context.GLError):
        gl.glCallList(name)
