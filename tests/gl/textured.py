"""Texturing programs of the conformance suite: filters, mipmaps, wraps, environments,
texgen, the texture matrix and client-array texture coordinates, each run on Mesa and on
phong.gl (registered into `gl.programs.PROGRAMS`)."""

from __future__ import annotations

import numpy as np

from gl.programs import H, W, material, program, setup_view, sphere


def checker(n=8, cells=2, a=(230, 40, 40), b=(40, 60, 220)) -> bytes:
    """An n x n RGB checkerboard of cells x cells squares, as bytes (rows of 3n bytes)."""
    i, j = np.mgrid[0:n, 0:n]
    on = ((i // cells + j // cells) % 2).astype(bool)
    img = np.where(on[..., None], np.array(a, np.uint8), np.array(b, np.uint8))
    return img.astype(np.uint8).tobytes()


def pattern(n=16, seed=3, channels=3) -> np.ndarray:
    """A smooth n x n colour pattern (uint8, (n, n, channels)) with some alpha variation."""
    y, x = np.mgrid[0:n, 0:n] / max(n - 1, 1)
    rng = np.random.default_rng(seed)
    img = np.stack([0.5 + 0.5 * np.sin(6 * x + rng.uniform(0, 3)),
                    0.5 + 0.5 * np.cos(5 * y + rng.uniform(0, 3)),
                    x * (1 - y) + 0.2, 0.3 + 0.7 * x], axis=-1)
    return np.clip(img[..., :channels] * 255, 0, 255).astype(np.uint8)


def bind_texture(g, image, width, height, fmt=None, internal=None, min_filter=None,
                 mag_filter=None, wrap=None):
    name = g.glGenTextures(1)
    g.glBindTexture(g.GL_TEXTURE_2D, name)
    fmt = g.GL_RGB if fmt is None else fmt
    g.glTexImage2D(g.GL_TEXTURE_2D, 0, fmt if internal is None else internal, width, height, 0,
                   fmt, g.GL_UNSIGNED_BYTE, image)
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER,
                      g.GL_NEAREST if min_filter is None else min_filter)
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MAG_FILTER,
                      g.GL_NEAREST if mag_filter is None else mag_filter)
    if wrap is not None:
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_WRAP_S, wrap)
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_WRAP_T, wrap)
    return name


def quad(g, x0, y0, x1, y1, s0=0.0, t0=0.0, s1=1.0, t1=1.0, z=0.0):
    g.glBegin(g.GL_QUADS)
    for (x, y), (s, t) in zip(((x0, y0), (x1, y0), (x1, y1), (x0, y1)),
                              ((s0, t0), (s1, t0), (s1, t1), (s0, t1)), strict=True):
        g.glTexCoord2f(s, t)
        g.glVertex3f(x, y, z)
    g.glEnd()


@program()
def tex_nearest_quad(g):
    """GL_NEAREST magnified on a rotated quad, GL_MODULATE with a colour."""
    setup_view(g)
    bind_texture(g, checker(8, 2), 8, 8)
    g.glEnable(g.GL_TEXTURE_2D)
    g.glColor3f(1.0, 0.8, 0.6)
    g.glRotatef(17.0, 0.0, 0.0, 1.0)
    g.glRotatef(-25.0, 1.0, 0.0, 0.0)
    quad(g, -1.3, -1.3, 1.3, 1.3)


@program()
def tex_linear_quad(g):
    """GL_LINEAR magnified, in perspective, GL_REPLACE."""
    setup_view(g)
    img = pattern(8)
    bind_texture(g, img.tobytes(), 8, 8, min_filter=g.GL_LINEAR, mag_filter=g.GL_LINEAR)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_REPLACE)
    g.glEnable(g.GL_TEXTURE_2D)
    g.glRotatef(-50.0, 1.0, 0.0, 0.0)
    g.glRotatef(10.0, 0.0, 0.0, 1.0)
    quad(g, -1.5, -1.5, 1.5, 1.5)


def _receding_plane(g, min_filter):
    """A 64x64 checker through gluBuild2DMipmaps, minified on a plane tilted away (levels 0
    to 4 of 6 in view)."""
    setup_view(g, eye=(0.0, 0.0, 4.0))
    name = g.glGenTextures(1)
    g.glBindTexture(g.GL_TEXTURE_2D, name)
    g.gluBuild2DMipmaps(g.GL_TEXTURE_2D, g.GL_RGB, 64, 64, g.GL_RGB, g.GL_UNSIGNED_BYTE,
                        checker(64, 4))
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, min_filter)
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MAG_FILTER, g.GL_LINEAR)
    g.glEnable(g.GL_TEXTURE_2D)
    g.glColor3f(1.0, 1.0, 1.0)
    g.glRotatef(-55.0, 1.0, 0.0, 0.0)  # axis-aligned derivatives: llvmpipe's rho, the
    quad(g, -2.5, -2.5, 2.5, 2.5, 0.0, 0.0, 3.0, 3.0)  # largest of |ds/dx|..., is GL's here


@program()
def tex_mipmap_trilinear_plane(g):
    """gluBuild2DMipmaps and GL_LINEAR_MIPMAP_LINEAR on a receding plane: phong.gl takes
    llvmpipe's level of detail (per 2x2 quad, its approximated log2: `quad_lod`)."""
    _receding_plane(g, g.GL_LINEAR_MIPMAP_LINEAR)


@program()
def tex_mipmap_linear_nearest_plane(g):
    """GL_LINEAR_MIPMAP_NEAREST: the rows where the level changes, as llvmpipe's."""
    _receding_plane(g, g.GL_LINEAR_MIPMAP_NEAREST)


LEVEL_STEP = 36  # green of mipmap level k in `level_colours`: 36 k


def level_colours(g, size=64, min_filter=None):
    """A size x size texture whose level k is one colour, red 200 and green 36 k (levels by
    glTexImage2D, GL_NEAREST mag filter): the green of a pixel says which level (or, blended
    by GL_LINEAR_MIPMAP_LINEAR, which lambda) the implementation chose."""
    name = g.glGenTextures(1)
    g.glBindTexture(g.GL_TEXTURE_2D, name)
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)  # rows of 3n bytes: 2x2 and 1x1 unpadded
    n, k = size, 0
    while True:
        img = np.zeros((n, n, 3), np.uint8)
        img[..., 0], img[..., 1] = 200, LEVEL_STEP * k
        g.glTexImage2D(g.GL_TEXTURE_2D, k, g.GL_RGB, n, n, 0, g.GL_RGB, g.GL_UNSIGNED_BYTE,
                       img.tobytes())
        if n == 1:
            break
        n, k = n // 2, k + 1
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER,
                      g.GL_NEAREST_MIPMAP_NEAREST if min_filter is None else min_filter)
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MAG_FILTER, g.GL_NEAREST)
    return name


def level_plane(g, min_filter=None, tilt=(70.0, 0.0, 1.0, 0.0), spin=23.0, repeat=9.0,
                width=W, height=H):
    """A plane receding sideways and turned, textured with `level_colours` repeated: levels
    0 to 5 in view, derivatives along neither axis (llvmpipe's top-left pixel of a quad and
    its exact rho^2 matter)."""
    setup_view(g, eye=(0.0, 0.0, 4.0), width=width, height=height)
    level_colours(g, min_filter=min_filter)
    g.glEnable(g.GL_TEXTURE_2D)
    g.glColor3f(1.0, 1.0, 1.0)
    g.glRotatef(*tilt)
    g.glRotatef(spin, 0.0, 0.0, 1.0)
    quad(g, -2.5, -2.5, 2.5, 2.5, 0.0, 0.0, repeat, repeat)


@program()
def tex_mipmap_level_colours(g):
    """GL_NEAREST_MIPMAP_NEAREST with a colour per level: the level boundaries, per 2x2
    quad, where llvmpipe draws them."""
    level_plane(g)


@program()
def tex_mipmap_level_colours_trilinear(g):
    """GL_LINEAR_MIPMAP_LINEAR with a colour per level: the blend shows lambda itself,
    llvmpipe's per quad with its piecewise-linear log2."""
    level_plane(g, g.GL_LINEAR_MIPMAP_LINEAR, tilt=(-62.0, 1.0, 0.0, 0.0), spin=-35.0)


@program(240, 100)
def tex_wrap_modes(g):
    """GL_REPEAT, GL_CLAMP_TO_EDGE and GL_MIRRORED_REPEAT side by side, coordinates -1 .. 2."""
    setup_view(g, width=240, height=100, eye=(0.0, 0.0, 4.2))
    img = pattern(4, seed=5)
    g.glEnable(g.GL_TEXTURE_2D)
    for k, wrap in enumerate((g.GL_REPEAT, g.GL_CLAMP_TO_EDGE, g.GL_MIRRORED_REPEAT)):
        bind_texture(g, img.tobytes(), 4, 4, mag_filter=g.GL_LINEAR, min_filter=g.GL_LINEAR,
                     wrap=wrap)
        x = -3.3 + 2.25 * k
        quad(g, x, -1.0, x + 2.0, 1.0, -1.0, -1.0, 2.0, 2.0)


@program(W, 120)
def tex_lit_sphere_separate_specular(g):
    """gluSphere with gluQuadricTexture, lit, GL_MODULATE, the specular added after
    texturing (GL_SEPARATE_SPECULAR_COLOR)."""
    setup_view(g)
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glLightModeli(g.GL_LIGHT_MODEL_COLOR_CONTROL, g.GL_SEPARATE_SPECULAR_COLOR)
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (1.0, 1.0, 1.5, 0.0))
    material(g, diffuse=(0.9, 0.9, 0.9, 1), specular=(0.8, 0.8, 0.8, 1), shininess=30)
    bind_texture(g, checker(16, 2), 16, 16, min_filter=g.GL_LINEAR, mag_filter=g.GL_LINEAR)
    g.glEnable(g.GL_TEXTURE_2D)
    g.glRotatef(-70.0, 1.0, 0.0, 0.0)
    g.glRotatef(20.0, 0.0, 0.0, 1.0)
    q = g.gluNewQuadric()
    g.gluQuadricNormals(q, g.GLU_SMOOTH)
    g.gluQuadricTexture(q, g.GL_TRUE)
    g.gluSphere(q, 1.4, 32, 16)


@program(W, 120)
def tex_glu_can_cylinder_and_disks(g):
    """A lit can: gluCylinder with gluQuadricTexture, a gluDisk lid and a gluPartialDisk
    label on the far side, all textured with GLU's coordinates (GL_MODULATE)."""
    setup_view(g)
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (1.0, 1.5, 2.0, 0.0))
    material(g, diffuse=(0.9, 0.9, 0.9, 1))
    bind_texture(g, pattern(16, seed=9).tobytes(), 16, 16, min_filter=g.GL_LINEAR,
                 mag_filter=g.GL_LINEAR)
    g.glEnable(g.GL_TEXTURE_2D)
    q = g.gluNewQuadric()
    g.gluQuadricTexture(q, g.GL_TRUE)
    g.glPushMatrix()
    g.glTranslatef(-1.4, -0.9, 0.0)
    g.glRotatef(-75.0, 1.0, 0.0, 0.0)
    g.glRotatef(25.0, 0.0, 0.0, 1.0)
    g.gluCylinder(q, 0.8, 0.6, 1.8, 24, 3)
    g.glTranslatef(0.0, 0.0, 1.8)
    g.gluDisk(q, 0.0, 0.6, 24, 2)
    g.glPopMatrix()
    g.glPushMatrix()
    g.glTranslatef(1.5, 0.0, 0.0)
    g.gluQuadricOrientation(q, g.GLU_INSIDE)
    g.glRotatef(180.0, 0.0, 1.0, 0.0)
    g.gluPartialDisk(q, 0.3, 1.1, 20, 3, 40.0, 250.0)
    g.glPopMatrix()


@program(240, 100)
def tex_clamp_and_border_colour(g):
    """GL 1.x's GL_CLAMP and GL_CLAMP_TO_BORDER with a border colour, coordinates -0.5 .. 1.5:
    linear filtering blends the border in at the image's edges (GL_CLAMP: half a texel),
    nearest shows it beyond them (GL_CLAMP_TO_BORDER); a luminance texture's border is its
    red, alpha 1; and GL_CLAMP_TO_BORDER under a mipmapped filter."""
    setup_view(g, width=240, height=100, eye=(0.0, 0.0, 5.2), depth=False)
    img = pattern(4, seed=13)
    g.glEnable(g.GL_TEXTURE_2D)
    cases = ((g.GL_CLAMP, g.GL_LINEAR, g.GL_LINEAR), (g.GL_CLAMP_TO_BORDER, g.GL_NEAREST,
                                                       g.GL_NEAREST),
             (g.GL_CLAMP_TO_BORDER, g.GL_LINEAR, g.GL_LINEAR_MIPMAP_LINEAR))
    for k, (wrap, mag, minf) in enumerate(cases):
        bind_texture(g, img.tobytes(), 4, 4, mag_filter=mag, min_filter=minf, wrap=wrap)
        if minf == g.GL_LINEAR_MIPMAP_LINEAR:
            g.gluBuild2DMipmaps(g.GL_TEXTURE_2D, g.GL_RGB, 4, 4, g.GL_RGB, g.GL_UNSIGNED_BYTE,
                                img.tobytes())
        g.glTexParameterfv(g.GL_TEXTURE_2D, g.GL_TEXTURE_BORDER_COLOR, (0.2, 0.9, 0.4, 1.0))
        x = -4.6 + 2.35 * k
        quad(g, x, -1.0, x + 2.1, 1.0, -0.5, -0.5, 1.5, 1.5)
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
    bind_texture(g, bytes([30, 200, 90, 250, 10, 160, 120, 60, 220]), 3, 3,
                 fmt=g.GL_LUMINANCE, mag_filter=g.GL_LINEAR, min_filter=g.GL_LINEAR,
                 wrap=g.GL_CLAMP)
    g.glTexParameterfv(g.GL_TEXTURE_2D, g.GL_TEXTURE_BORDER_COLOR, (0.9, 0.1, 0.1, 0.3))
    quad(g, 2.5, -1.0, 4.6, 1.0, -0.5, -0.5, 1.5, 1.5)


@program(240, 100)
def tex_env_modulate_decal_replace(g):
    """An RGBA texture with varying alpha on three smooth-coloured quads: GL_MODULATE,
    GL_DECAL, GL_REPLACE; and a GL_LUMINANCE texture (3 texels a row: GL_UNPACK_ALIGNMENT
    1) modulating a fourth."""
    setup_view(g, width=240, height=100, eye=(0.0, 0.0, 4.6), depth=False)
    img = pattern(8, seed=7, channels=4)
    bind_texture(g, img.tobytes(), 8, 8, fmt=g.GL_RGBA, min_filter=g.GL_LINEAR,
                 mag_filter=g.GL_LINEAR)
    g.glEnable(g.GL_TEXTURE_2D)
    for k, mode in enumerate((g.GL_MODULATE, g.GL_DECAL, g.GL_REPLACE)):
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, mode)
        x = -4.2 + 2.1 * k
        g.glBegin(g.GL_QUADS)
        for (vx, vy), (s, t), c in zip(((x, -1), (x + 1.9, -1), (x + 1.9, 1), (x, 1)),
                                       ((0, 0), (1, 0), (1, 1), (0, 1)),
                                       ((1, .2, .2), (.2, 1, .2), (.2, .2, 1), (1, 1, 1)),
                                       strict=True):
            g.glColor3f(*c)
            g.glTexCoord2f(s, t)
            g.glVertex3f(vx, vy, 0.0)
        g.glEnd()
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
    lum = bytes([30, 200, 90, 250, 10, 160, 120, 60, 220])
    bind_texture(g, lum, 3, 3, fmt=g.GL_LUMINANCE, mag_filter=g.GL_NEAREST)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_MODULATE)
    g.glColor3f(1.0, 0.9, 0.3)
    quad(g, 2.1, -1.0, 4.0, 1.0)


@program()
def glut_tex_sphere_map_teapot(g):
    """glutSolidTeapot, lit, with GL_SPHERE_MAP texgen on S and T (freeglut's own texture
    coordinates are replaced by the generated ones)."""
    setup_view(g, eye=(0.0, 1.0, 4.0))
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (1.0, 2.0, 2.0, 0.0))
    material(g, diffuse=(1, 1, 1, 1))
    img = pattern(32, seed=11)
    bind_texture(g, img.tobytes(), 32, 32, min_filter=g.GL_LINEAR, mag_filter=g.GL_LINEAR)
    g.glTexGeni(g.GL_S, g.GL_TEXTURE_GEN_MODE, g.GL_SPHERE_MAP)
    g.glTexGeni(g.GL_T, g.GL_TEXTURE_GEN_MODE, g.GL_SPHERE_MAP)
    g.glEnable(g.GL_TEXTURE_GEN_S)
    g.glEnable(g.GL_TEXTURE_GEN_T)
    g.glEnable(g.GL_TEXTURE_2D)
    g.glFrontFace(g.GL_CW)
    g.glRotatef(30.0, 0.0, 1.0, 0.0)
    g.glutSolidTeapot(1.0)
    g.glFrontFace(g.GL_CCW)


@program()
def tex_client_arrays_and_lists(g):
    """Texture coordinates from glTexCoordPointer (glDrawArrays, glDrawElements) and from a
    display list (glTexCoord inside glBegin/glEnd, replayed)."""
    setup_view(g, depth=False)
    img = pattern(8, seed=13)
    bind_texture(g, img.tobytes(), 8, 8, min_filter=g.GL_LINEAR, mag_filter=g.GL_LINEAR)
    g.glEnable(g.GL_TEXTURE_2D)
    g.glColor3f(1.0, 1.0, 1.0)
    verts = np.array([[-2.0, 0.1, 0], [-0.1, 0.1, 0], [-0.1, 1.4, 0], [-2.0, 1.4, 0]],
                     np.float32)
    coords = np.array([[0, 0], [2, 0], [2, 1.5], [0, 1.5]], np.float32)
    g.glEnableClientState(g.GL_VERTEX_ARRAY)
    g.glEnableClientState(g.GL_TEXTURE_COORD_ARRAY)
    g.glVertexPointer(3, g.GL_FLOAT, 0, verts)
    g.glTexCoordPointer(2, g.GL_FLOAT, 0, coords)
    g.glDrawArrays(g.GL_QUADS, 0, 4)
    verts2 = verts + np.array([2.1, 0, 0], np.float32)
    coords3 = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], np.float64)
    g.glVertexPointer(3, g.GL_FLOAT, 0, verts2)
    g.glTexCoordPointer(3, g.GL_DOUBLE, 0, coords3)
    g.glDrawElements(g.GL_TRIANGLES, 6, g.GL_UNSIGNED_INT, np.array([0, 1, 2, 0, 2, 3],
                                                                     np.uint32))
    g.glDisableClientState(g.GL_TEXTURE_COORD_ARRAY)
    g.glDisableClientState(g.GL_VERTEX_ARRAY)
    lst = g.glGenLists(1)
    g.glNewList(lst, g.GL_COMPILE)
    g.glBegin(g.GL_TRIANGLE_FAN)
    for k in range(8):
        a = 2 * np.pi * k / 8
        g.glTexCoord2d(0.5 + 0.6 * np.cos(a), 0.5 + 0.6 * np.sin(a))
        g.glVertex2f(float(0.9 * np.cos(a)), float(-0.7 + 0.6 * np.sin(a)))
    g.glEnd()
    g.glEndList()
    g.glCallList(lst)


@program()
def tex_matrix_and_object_linear(g):
    """The texture matrix (scale and rotate in GL_TEXTURE) on glTexCoord, and GL_OBJECT_LINEAR
    / GL_EYE_LINEAR texgen with glTexGenfv planes."""
    setup_view(g, depth=False)
    img = pattern(8, seed=17)
    bind_texture(g, img.tobytes(), 8, 8, min_filter=g.GL_LINEAR, mag_filter=g.GL_LINEAR)
    g.glEnable(g.GL_TEXTURE_2D)
    g.glColor3f(1.0, 1.0, 1.0)
    g.glMatrixMode(g.GL_TEXTURE)
    g.glTranslatef(0.5, 0.5, 0.0)
    g.glRotatef(30.0, 0.0, 0.0, 1.0)
    g.glScalef(1.5, 1.5, 1.0)
    g.glMatrixMode(g.GL_MODELVIEW)
    quad(g, -2.0, 0.1, -0.1, 1.4)
    g.glMatrixMode(g.GL_TEXTURE)
    g.glLoadIdentity()
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glTexGeni(g.GL_S, g.GL_TEXTURE_GEN_MODE, g.GL_OBJECT_LINEAR)
    g.glTexGenfv(g.GL_S, g.GL_OBJECT_PLANE, (0.5, 0.2, 0.0, 0.1))
    g.glTexGeni(g.GL_T, g.GL_TEXTURE_GEN_MODE, g.GL_EYE_LINEAR)
    g.glTexGenfv(g.GL_T, g.GL_EYE_PLANE, (0.1, 0.6, 0.0, 0.2))
    g.glEnable(g.GL_TEXTURE_GEN_S)
    g.glEnable(g.GL_TEXTURE_GEN_T)
    g.glTranslatef(0.2, 0.0, 0.0)
    g.glRotatef(15.0, 0.0, 0.0, 1.0)
    quad(g, 0.0, 0.0, 1.9, 1.3)
    g.glDisable(g.GL_TEXTURE_GEN_S)
    g.glDisable(g.GL_TEXTURE_GEN_T)
    g.glLoadIdentity()
    g.gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    quad(g, -1.0, -1.5, 1.0, -0.2, 0.2, 0.2, 0.8, 0.8)


@program()
def tex_flat_incomplete_and_subimage(g):
    """GL_FLAT shading textured; glTexSubImage2D changing texels between two draws; an
    incomplete texture (mipmapped min filter, one level) samples black as in Mesa."""
    setup_view(g, depth=False)
    g.glShadeModel(g.GL_FLAT)
    img = pattern(8, seed=19)
    bind_texture(g, img.tobytes(), 8, 8)
    g.glEnable(g.GL_TEXTURE_2D)
    g.glBegin(g.GL_TRIANGLES)
    for (x, y), c, st in zip(((-2.0, 0.0), (-0.2, 0.0), (-1.1, 1.5)),
                             ((1, 0, 0), (0, 1, 0), (0.9, 0.9, 1.0)),
                             ((0, 0), (1, 0), (0.5, 1)), strict=True):
        g.glColor3f(*c)
        g.glTexCoord2f(*st)
        g.glVertex2f(x, y)
    g.glEnd()
    g.glTexSubImage2D(g.GL_TEXTURE_2D, 0, 2, 2, 4, 4, g.GL_RGB, g.GL_UNSIGNED_BYTE,
                      bytes([250, 250, 20] * 16))
    quad(g, 0.1, 0.0, 1.9, 1.5)
    g.glShadeModel(g.GL_SMOOTH)
    name = g.glGenTextures(1)
    g.glBindTexture(g.GL_TEXTURE_2D, name)
    g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGB, 8, 8, 0, g.GL_RGB, g.GL_UNSIGNED_BYTE,
                   img.tobytes())
    g.glColor3f(1.0, 1.0, 1.0)
    quad(g, -1.0, -1.5, 1.0, -0.2)
    g.glDisable(g.GL_TEXTURE_2D)
    g.glColor3f(0.3, 0.8, 0.3)
    quad(g, 1.2, -1.5, 2.2, -0.2)


def cube_faces(n=16) -> list[np.ndarray]:
    """Six n x n RGB faces (+X, -X, +Y, -Y, +Z, -Z) that tell a wrong face or orientation
    apart: three solid colours, a checker, and two smooth patterns ramped along s and t."""
    s, t = np.mgrid[0:n, 0:n][::-1] / max(n - 1, 1)  # row 0 first: t = 0
    ramp = np.stack([40 + 200 * s, 40 + 200 * t, 200 - 150 * s * t], axis=-1)
    i, j = np.mgrid[0:n, 0:n]
    check = np.where((((i // 4) + (j // 3)) % 2).astype(bool)[..., None],
                     np.array([40, 180, 60]), np.array([230, 230, 90]))
    solid = [np.broadcast_to(np.array(c, float), (n, n, 3))
             for c in ((220, 60, 50), (60, 90, 230), (240, 160, 40))]
    faces = [solid[0], check, solid[1], pattern(n, seed=23).astype(float), ramp, solid[2]]
    return [np.clip(f, 0, 255).astype(np.uint8) for f in faces]


def bind_cube(g, n=16, min_filter=None, mipmaps=False):
    """A cube map of `cube_faces` (by glTexImage2D per face, or gluBuild2DMipmaps per face
    with mipmaps), GL_LINEAR magnified, `min_filter` (GL_LINEAR) minified."""
    name = g.glGenTextures(1)
    g.glBindTexture(g.GL_TEXTURE_CUBE_MAP, name)
    for k, img in enumerate(cube_faces(n)):
        target = g.GL_TEXTURE_CUBE_MAP_POSITIVE_X + k
        if mipmaps:
            g.gluBuild2DMipmaps(target, g.GL_RGB, n, n, g.GL_RGB, g.GL_UNSIGNED_BYTE,
                                img.tobytes())
        else:
            g.glTexImage2D(target, 0, g.GL_RGB, n, n, 0, g.GL_RGB, g.GL_UNSIGNED_BYTE,
                           img.tobytes())
    g.glTexParameteri(g.GL_TEXTURE_CUBE_MAP, g.GL_TEXTURE_MIN_FILTER,
                      g.GL_LINEAR if min_filter is None else min_filter)
    g.glTexParameteri(g.GL_TEXTURE_CUBE_MAP, g.GL_TEXTURE_MAG_FILTER, g.GL_LINEAR)
    for wrap in (g.GL_TEXTURE_WRAP_S, g.GL_TEXTURE_WRAP_T):
        g.glTexParameteri(g.GL_TEXTURE_CUBE_MAP, wrap, g.GL_CLAMP_TO_EDGE)
    return name


def _texgen(g, mode):
    for coord, cap in ((g.GL_S, g.GL_TEXTURE_GEN_S), (g.GL_T, g.GL_TEXTURE_GEN_T),
                       (g.GL_R, g.GL_TEXTURE_GEN_R)):
        g.glTexGeni(coord, g.GL_TEXTURE_GEN_MODE, mode)
        g.glEnable(cap)


@program(W, 120)
def tex_cube_reflection_sphere(g):
    """A lit gluSphere reflecting a cube map (GL_REFLECTION_MAP on S, T and R, GL_LINEAR,
    GL_MODULATE): every face shows, each in its orientation; a 2D texture enabled too loses
    to the cube map (GL 2.1 §3.8.15)."""
    setup_view(g)
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (1.0, 1.5, 2.0, 0.0))
    material(g, ambient=(0.3, 0.3, 0.3, 1), diffuse=(0.9, 0.9, 0.9, 1))
    bind_texture(g, checker(8, 2), 8, 8)
    g.glEnable(g.GL_TEXTURE_2D)
    bind_cube(g)
    _texgen(g, g.GL_REFLECTION_MAP)
    g.glEnable(g.GL_TEXTURE_CUBE_MAP)
    g.glRotatef(25.0, 1.0, 0.0, 0.0)
    g.glRotatef(-30.0, 0.0, 1.0, 0.0)
    sphere(g, 1.5, 40, 20)


@program(W, 120)
def tex_cube_normal_map_and_coords(g):
    """GL_NORMAL_MAP texgen on a sphere and explicit (s, t, r) coordinates (glTexCoord3f in
    glBegin/glEnd, glTexCoordPointer(3, ...) with glDrawArrays, glTexCoord4f whose q < 0
    only turns the direction round) under a rotated texture matrix, GL_REPLACE."""
    setup_view(g, eye=(0.0, 0.0, 5.5))
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_REPLACE)
    bind_cube(g)
    g.glEnable(g.GL_TEXTURE_CUBE_MAP)
    g.glMatrixMode(g.GL_TEXTURE)
    g.glRotatef(35.0, 0.3, 1.0, 0.2)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glPushMatrix()
    g.glTranslatef(-1.3, 0.0, 0.0)
    _texgen(g, g.GL_NORMAL_MAP)
    sphere(g, 1.1, 32, 16)
    for cap in (g.GL_TEXTURE_GEN_S, g.GL_TEXTURE_GEN_T, g.GL_TEXTURE_GEN_R):
        g.glDisable(cap)
    g.glPopMatrix()
    g.glBegin(g.GL_QUADS)  # a quad looking across the +Z, +X and -Y faces
    for (x, y), r in zip(((0.3, 0.1), (2.4, 0.1), (2.4, 1.4), (0.3, 1.4)),
                         ((-0.4, -0.9, 1.0), (1.0, -0.8, 0.4), (1.0, 0.5, 0.3),
                          (-0.5, 0.4, 1.0)), strict=True):
        g.glTexCoord3f(*r)
        g.glVertex2f(x, y)
    g.glEnd()
    verts = np.array([[0.3, -1.4], [2.4, -1.4], [2.4, -0.1], [0.3, -0.1]], np.float32)
    coords = np.array([[-1.0, 0.6, -0.5], [0.2, 1.0, -0.6], [0.5, 0.3, -1.0],
                       [-0.9, -0.2, -0.8]], np.float32)  # -X, +Y and -Z
    g.glEnableClientState(g.GL_VERTEX_ARRAY)
    g.glEnableClientState(g.GL_TEXTURE_COORD_ARRAY)
    g.glVertexPointer(2, g.GL_FLOAT, 0, verts)
    g.glTexCoordPointer(3, g.GL_FLOAT, 0, coords)
    g.glDrawArrays(g.GL_QUADS, 0, 4)
    g.glDisableClientState(g.GL_TEXTURE_COORD_ARRAY)
    g.glDisableClientState(g.GL_VERTEX_ARRAY)
    g.glBegin(g.GL_TRIANGLES)  # q = -2: Mesa divides by q, which turns the direction round
    for (x, y), r in zip(((-2.4, -1.5), (-0.5, -1.5), (-1.4, -0.9)),
                         ((0.3, -1.0, 0.2), (-0.4, -1.0, -0.3), (0.1, -0.6, 0.8)), strict=True):
        g.glTexCoord4f(*r, -2.0)
        g.glVertex2f(x, y)
    g.glEnd()


@program()
def tex_cube_mipmapped_sphere(g):
    """gluBuild2DMipmaps on each face target and GL_LINEAR_MIPMAP_LINEAR on a small
    reflecting sphere, minified most at its rim: llvmpipe's per-pixel level of detail of a
    cube map (its quad derivatives through each pixel's face projection, `cube_texture`)."""
    setup_view(g)
    bind_cube(g, 64, min_filter=g.GL_LINEAR_MIPMAP_LINEAR, mipmaps=True)
    _texgen(g, g.GL_REFLECTION_MAP)
    g.glEnable(g.GL_TEXTURE_CUBE_MAP)
    g.glRotatef(25.0, 1.0, 0.0, 0.0)
    sphere(g, 0.8, 40, 20)


@program()
def tex_cube_mipmap_level_colours(g):
    """A cube map whose level k is one colour (green 36 k, blue 30 per face) under
    GL_LINEAR_MIPMAP_LINEAR on a receding plane looking across five faces: the blend shows
    lambda itself, per pixel, on each face and across the edges."""
    setup_view(g, eye=(0.0, 0.0, 4.0))
    name = g.glGenTextures(1)
    g.glBindTexture(g.GL_TEXTURE_CUBE_MAP, name)
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
    for face in range(6):
        n, k = 64, 0
        while n >= 1:
            img = np.zeros((n, n, 3), np.uint8)
            img[..., 0], img[..., 1], img[..., 2] = 200, LEVEL_STEP * k, 30 * face
            g.glTexImage2D(g.GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, k, g.GL_RGB, n, n, 0,
                           g.GL_RGB, g.GL_UNSIGNED_BYTE, img.tobytes())
            n, k = n // 2, k + 1
    g.glTexParameteri(g.GL_TEXTURE_CUBE_MAP, g.GL_TEXTURE_MIN_FILTER,
                      g.GL_LINEAR_MIPMAP_LINEAR)
    g.glTexParameteri(g.GL_TEXTURE_CUBE_MAP, g.GL_TEXTURE_MAG_FILTER, g.GL_NEAREST)
    g.glEnable(g.GL_TEXTURE_CUBE_MAP)
    g.glRotatef(-60.0, 1.0, 0.0, 0.0)
    g.glRotatef(20.0, 0.0, 0.0, 1.0)
    g.glBegin(g.GL_QUADS)
    for x, y in ((-2.0, -2.0), (2.0, -2.0), (2.0, 2.0), (-2.0, 2.0)):
        g.glTexCoord3f(0.8 * x, 0.8 * y, 1.0)  # +Z in the middle, +-X and +-Y around
        g.glVertex2f(x, y)
    g.glEnd()


# GL 2.1 table 3.22 per base internal format: the channels of one RGBA pattern each texture
# is given (as GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_RGB or GL_RGBA data; GL_ALPHA's as
# GL_ALPHA), by internal format
ENV_FORMATS = (("GL_RGB", (0, 1, 2)), ("GL_RGBA", (0, 1, 2, 3)), ("GL_LUMINANCE", (0,)),
               ("GL_LUMINANCE_ALPHA", (0, 3)), ("GL_INTENSITY", (1,)), ("GL_ALPHA", (3,)))
ENV_COLOR = (0.9, 0.35, 0.1, 0.75)  # GL_TEXTURE_ENV_COLOR (Cc, Ac) of GL_BLEND


def env_format_textures(g, n=8, seed=11) -> list[int]:
    """One n x n GL_LINEAR texture per base format of ENV_FORMATS, from one RGBA pattern."""
    img = pattern(n, seed=seed, channels=4)
    names = []
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
    for internal, channels in ENV_FORMATS:
        data = np.ascontiguousarray(img[..., list(channels)])
        fmt = {1: g.GL_ALPHA if internal == "GL_ALPHA" else g.GL_LUMINANCE,
               2: g.GL_LUMINANCE_ALPHA, 3: g.GL_RGB, 4: g.GL_RGBA}[len(channels)]
        names.append(bind_texture(g, data.tobytes(), n, n, fmt=fmt,
                                  internal=getattr(g, internal), min_filter=g.GL_LINEAR,
                                  mag_filter=g.GL_LINEAR))
    return names


@program(256, 128)
def tex_env_add_blend_formats(g):
    """GL_ADD, GL_BLEND (GL_TEXTURE_ENV_COLOR ENV_COLOR), GL_REPLACE and GL_MODULATE (rows,
    bottom up) on RGB, RGBA, LUMINANCE, LUMINANCE_ALPHA, INTENSITY and ALPHA textures
    (columns) in the bottom half: quads with smooth colours whose alpha varies, bright enough
    that GL_ADD saturates in places. The suite compares RGB only, so the top half shows the
    bottom half's alpha: read back with glReadPixels(GL_ALPHA) and drawn texel for pixel as a
    GL_LUMINANCE texture (GL_REPLACE, GL_NEAREST), which checks each row's A of table 3.22
    too (GL_ADD's Af + It on an intensity texture, GL_BLEND's Af(1 - It) + Ac·It, GL_REPLACE's
    At on an alpha texture)."""
    w, h = 256, 128
    g.glViewport(0, 0, w, h)
    g.glClearColor(0.05, 0.05, 0.1, 0.5)
    g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
    g.glEnable(g.GL_DEPTH_TEST)
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    g.glOrtho(0.0, w, 0.0, h, -1.0, 1.0)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()
    names = env_format_textures(g)
    g.glTexEnvfv(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_COLOR, ENV_COLOR)
    g.glEnable(g.GL_TEXTURE_2D)
    colours = ((0.9, 0.3, 0.2, 0.9), (0.2, 0.8, 0.3, 0.35), (0.3, 0.3, 0.9, 0.7),
               (0.8, 0.8, 0.75, 1.0))
    for row, mode in enumerate((g.GL_ADD, g.GL_BLEND, g.GL_REPLACE, g.GL_MODULATE)):
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, mode)
        for col, name in enumerate(names):
            g.glBindTexture(g.GL_TEXTURE_2D, name)
            x0, y0 = 4 + 42 * col, 1 + 16 * row
            g.glBegin(g.GL_QUADS)
            for (x, y), (s, t), c in zip(((x0, y0), (x0 + 38, y0), (x0 + 38, y0 + 14),
                                          (x0, y0 + 14)),
                                         ((0, 0), (1, 0), (1, 1), (0, 1)), colours,
                                         strict=True):
                g.glColor4f(*c)
                g.glTexCoord2f(s, t)
                g.glVertex3f(x, y, 0.0)
            g.glEnd()
    alpha = bytes(g.glReadPixels(0, 0, w, h // 2, g.GL_ALPHA, g.GL_UNSIGNED_BYTE))
    bind_texture(g, alpha, w, h // 2, fmt=g.GL_LUMINANCE)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_REPLACE)
    quad(g, 0.0, h // 2, w, h)
