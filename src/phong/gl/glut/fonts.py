"""GLUT's text: bitmap characters (glBitmap at the raster position) and stroke characters
(lines in model space), as freeglut draws them, with glyphs made from Pillow's bundled font.

freeglut's own glyph tables (X11's misc-fixed and Adobe's Helvetica and Times bitmaps, the
Hershey-style Roman strokes) are not shipped here: each GLUT font is drawn with Pillow's
bundled sans-serif (FreeType, `ImageFont.load_default`) at the GLUT font's pixel size, with
freeglut's line heights and, for the fixed fonts, its character cells (8 x 13, 9 x 15) and
Mono Roman's 104.76-unit advance. So text appears where and as large as in freeglut, in
another typeface: its pixels are not freeglut's (the GLUT conformance comparison counts text
as edges).

- glutBitmapCharacter(font, c): glBitmap(w, h, xorig, yorig, advance, 0, glyph), drawn in the
  raster colour; glutBitmapString draws a string, a newline going back to the line's start
  and down by the font's height (freeglut's).
- glutStrokeCharacter(font, c): the glyph's outline (marching squares over a 128-pixel
  rendering) as GL_LINES in GLUT's stroke units (119.05 above the baseline, 33.33 below),
  then glTranslatef(advance, 0, 0), as freeglut does; the lines take the current colour,
  transform, line width and lighting like any.
"""

from __future__ import annotations

import functools

import numpy as np

from phong.gl import constants as C
from phong.gl.api.command import command
from phong.gl.api.pixels import draw_bitmap, raster

# font -> (pixel size, line height, fixed advance or None): freeglut's fg_font_data.c heights
BITMAP = {int(C.GLUT_BITMAP_8_BY_13): (13, 14, 8), int(C.GLUT_BITMAP_9_BY_15): (15, 16, 9),
          int(C.GLUT_BITMAP_TIMES_ROMAN_10): (10, 14, None),
          int(C.GLUT_BITMAP_TIMES_ROMAN_24): (24, 29, None),
          int(C.GLUT_BITMAP_HELVETICA_10): (10, 14, None),
          int(C.GLUT_BITMAP_HELVETICA_12): (12, 16, None),
          int(C.GLUT_BITMAP_HELVETICA_18): (18, 23, None)}
# font -> fixed advance in stroke units, or None (proportional); GLUT's Roman: 119.05 up,
# 33.33 down, 152.38 in all (glutStrokeHeight)
STROKE = {int(C.GLUT_STROKE_ROMAN): None, int(C.GLUT_STROKE_MONO_ROMAN): 104.76}
STROKE_ASCENT, STROKE_HEIGHT = 119.05, 152.381
FONT_NAMES = {int(getattr(C, n)): n for n in (
    "GLUT_BITMAP_8_BY_13", "GLUT_BITMAP_9_BY_15", "GLUT_BITMAP_TIMES_ROMAN_10",
    "GLUT_BITMAP_TIMES_ROMAN_24", "GLUT_BITMAP_HELVETICA_10", "GLUT_BITMAP_HELVETICA_12",
    "GLUT_BITMAP_HELVETICA_18", "GLUT_STROKE_ROMAN", "GLUT_STROKE_MONO_ROMAN")}
_STROKE_PIXELS = 128  # the rendering the outlines are traced from


def _font_id(font, call: str, table: dict) -> int:
    try:
        key = int(font)
    except (TypeError, ValueError, OverflowError):
        key = -1
    if key not in table:
        from phong.gl.context import GLArgumentError

        names = ", ".join(FONT_NAMES[k] for k in table)
        raise GLArgumentError(f"{call}: font is {font!r:.40}; expected one of {names}")
    return key


def _font_first(cmd, table: dict):
    """The public command: its font checked before it runs, so that a bad one is refused
    before anything changes (compiled into a display list)."""
    name = cmd.__name__

    @functools.wraps(cmd)
    def call(*args):
        if args:
            _font_id(args[0], name, table)
        return cmd(*args)

    call.gl_impl = cmd.gl_impl  # type: ignore[attr-defined]
    return call


@functools.lru_cache(maxsize=8)
def _pil_font(size: int):
    from PIL import ImageFont

    return ImageFont.load_default(size=size)


@functools.lru_cache(maxsize=4096)
def bitmap_glyph(font: int, code: int) -> tuple[int, int, float, float, float, np.ndarray]:
    """(width, height, xorig, yorig, advance, mask (height, width) bool, bottom row first)
    of character `code` in bitmap font `font`."""
    size, _, cell = BITMAP[font]
    ch = chr(code) if 32 <= code < 0x110000 and chr(code).isprintable() else ""
    f = _pil_font(size)
    if cell is not None:
        advance = float(cell)
    else:
        advance = float(round(f.getlength(ch))) if ch else 0.0
    if not ch or ch.isspace():
        return 0, 0, 0.0, 0.0, advance, np.zeros((0, 0), bool)
    from PIL import Image, ImageDraw

    left, top, right, bottom = f.getbbox(ch)
    w, h = max(right - left, 1), max(bottom - top, 1)
    img = Image.new("L", (w, h), 0)
    ImageDraw.Draw(img).text((-left, -top), ch, fill=255, font=f)
    mask = np.asarray(img)[::-1] >= 128
    ascent, _ = f.getmetrics()
    xorig = -float(left) - ((cell - (right - left)) / 2.0 if cell is not None else 0.0)
    yorig = float(bottom - ascent)  # rows below the baseline
    return w, h, float(round(xorig)), yorig, advance, mask


def _text(string) -> list[int]:
    if isinstance(string, (bytes, bytearray)):
        return list(bytes(string))
    if isinstance(string, str):
        return [ord(c) for c in string]
    from phong.gl.context import GLArgumentError

    raise GLArgumentError(f"string is {type(string).__name__}; expected str or bytes")


def _code(character, call: str) -> int:
    """The character's code: an int (C's), or a one-character str or bytes (PyOpenGL's
    programs pass both)."""
    if isinstance(character, (bytes, str)) and len(character) == 1:
        return ord(character)
    return int(character)


@command
def glutBitmapCharacter(ctx, font, character):
    f = _font_id(font, "glutBitmapCharacter", BITMAP)
    w, h, xo, yo, adv, mask = bitmap_glyph(f, _code(character, "glutBitmapCharacter"))
    draw_bitmap(ctx, w, h, xo, yo, adv, 0.0, mask if mask.size else None)


@command
def glutBitmapString(ctx, font, string):
    f = _font_id(font, "glutBitmapString", BITMAP)
    start = raster(ctx).x
    for code in _text(string):
        if code == 10:  # freeglut: back to the line's start, down one line
            pos = raster(ctx)
            draw_bitmap(ctx, 0, 0, 0.0, 0.0, start - pos.x, -float(BITMAP[f][1]), None)
            continue
        w, h, xo, yo, adv, mask = bitmap_glyph(f, code)
        draw_bitmap(ctx, w, h, xo, yo, adv, 0.0, mask if mask.size else None)


@command(listable=False)
def glutBitmapWidth(ctx, font, character):
    f = _font_id(font, "glutBitmapWidth", BITMAP)
    return int(bitmap_glyph(f, _code(character, "glutBitmapWidth"))[4])


@command(listable=False)
def glutBitmapLength(ctx, font, string):
    f = _font_id(font, "glutBitmapLength", BITMAP)
    lines = [0]
    for code in _text(string):
        if code == 10:
            lines.append(0)
        else:
            lines[-1] += int(bitmap_glyph(f, code)[4])
    return max(lines)


@command(listable=False)
def glutBitmapHeight(ctx, font):
    return BITMAP[_font_id(font, "glutBitmapHeight", BITMAP)][1]


# ---------------------------------------------------------------------------------- strokes
_EDGES = {  # marching squares: corner bits tl=8, tr=4, br=2, bl=1 -> segments between edges
    1: ((3, 2),), 2: ((2, 1),), 3: ((3, 1),), 4: ((0, 1),), 5: ((3, 0), (2, 1)), 6: ((0, 2),),
    7: ((3, 0),), 8: ((3, 0),), 9: ((0, 2),), 10: ((0, 1), (3, 2)), 11: ((0, 1),),
    12: ((3, 1),), 13: ((2, 1),), 14: ((3, 2),)}
# edge k's midpoint in the cell (x right, y down): top, right, bottom, left
_MID = np.array([(0.5, 0.0), (1.0, 0.5), (0.5, 1.0), (0.0, 0.5)])


@functools.lru_cache(maxsize=1024)
def stroke_glyph(font: int, code: int) -> tuple[np.ndarray, float]:
    """((S, 2, 2) segments in stroke units, y up from the baseline, advance) of character
    `code`: its outline traced by marching squares."""
    fixed = STROKE[font]
    ch = chr(code) if 32 <= code < 0x110000 and chr(code).isprintable() else ""
    f = _pil_font(_STROKE_PIXELS)
    ascent, _ = f.getmetrics()
    scale = STROKE_ASCENT / ascent
    width = f.getlength(ch) * scale if ch else 0.0
    advance = fixed if fixed is not None else width
    if not ch or ch.isspace():
        return np.zeros((0, 2, 2)), float(advance)
    from PIL import Image, ImageDraw

    left, top, right, bottom = f.getbbox(ch)
    img = Image.new("L", (right - left + 2, bottom - top + 2), 0)
    ImageDraw.Draw(img).text((1 - left, 1 - top), ch, fill=255, font=f)
    a = (np.asarray(img) >= 128).astype(np.int8)
    code4 = a[:-1, :-1] * 8 + a[:-1, 1:] * 4 + a[1:, 1:] * 2 + a[1:, :-1]
    segs = []
    for case, pairs in _EDGES.items():
        ys, xs = np.nonzero(code4 == case)
        if not ys.size:
            continue
        corner = np.stack([xs, ys], axis=1).astype(np.float64)
        for e0, e1 in pairs:
            segs.append(np.stack([corner + _MID[e0], corner + _MID[e1]], axis=1))
    seg = np.concatenate(segs) if segs else np.zeros((0, 2, 2))
    # pixels -> stroke units: x from the glyph's left bearing, y up from the baseline
    x = (seg[..., 0] - 1 + left) * scale
    y = (ascent - (seg[..., 1] - 1 + top)) * scale
    if fixed is not None:
        x += (fixed - width) / 2.0
    return np.stack([x, y], axis=-1), float(advance)


def _stroke(font: int, code: int) -> None:
    from phong.gl.api import geometry
    from phong.gl.api.matrices import glTranslatef

    glBegin, glEnd, glVertex2f = geometry.glBegin, geometry.glEnd, vars(geometry)["glVertex2f"]
    seg, advance = stroke_glyph(font, code)
    if seg.size:
        glBegin(C.GL_LINES)
        for (x0, y0), (x1, y1) in seg.tolist():
            glVertex2f(x0, y0)
            glVertex2f(x1, y1)
        glEnd()
    glTranslatef(advance, 0.0, 0.0)


@command(listable=False)
def glutStrokeCharacter(ctx, font, character):
    _stroke(_font_id(font, "glutStrokeCharacter", STROKE), _code(character, "glutStroke"))


@command(listable=False)
def glutStrokeString(ctx, font, string):
    f = _font_id(font, "glutStrokeString", STROKE)
    from phong.gl.api.matrices import glTranslatef

    line = 0.0
    for code in _text(string):
        if code == 10:  # freeglut: back to the start, down one line
            glTranslatef(-line, -STROKE_HEIGHT, 0.0)
            line = 0.0
            continue
        _stroke(f, code)
        line += stroke_glyph(f, code)[1]


@command(listable=False)
def glutStrokeWidth(ctx, font, character):
    f = _font_id(font, "glutStrokeWidth", STROKE)
    return int(round(stroke_glyph(f, _code(character, "glutStrokeWidth"))[1]))


@command(listable=False)
def glutStrokeLength(ctx, font, string):
    f = _font_id(font, "glutStrokeLength", STROKE)
    lines = [0.0]
    for code in _text(string):
        if code == 10:
            lines.append(0.0)
        else:
            lines[-1] += stroke_glyph(f, code)[1]
    return int(round(max(lines)))


@command(listable=False)
def glutStrokeHeight(ctx, font):
    _font_id(font, "glutStrokeHeight", STROKE)
    return STROKE_HEIGHT


for _name, _table in (("glutBitmapCharacter", BITMAP), ("glutBitmapString", BITMAP),
                      ("glutBitmapWidth", BITMAP), ("glutBitmapLength", BITMAP),
                      ("glutBitmapHeight", BITMAP), ("glutStrokeCharacter", STROKE),
                      ("glutStrokeString", STROKE), ("glutStrokeWidth", STROKE),
                      ("glutStrokeLength", STROKE), ("glutStrokeHeight", STROKE)):
    globals()[_name] = _font_first(globals()[_name], _table)
