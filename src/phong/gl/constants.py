"""OpenGL 1.x, GLU and GLUT enumerants, with the values of the GL headers (and PyOpenGL).

Each is a `GLenum`, an int that prints its name, as PyOpenGL's constants do.
"""

from __future__ import annotations

from phong.gl import enumerants as _enumerants


class GLenum(int):
    """An OpenGL enumerant: compares and hashes as its value, prints as its name."""

    def __new__(cls, value: int, name: str):
        obj = super().__new__(cls, value)
        obj.name = name
        return obj

    def __repr__(self) -> str:
        return self.name

    __str__ = __repr__


_VALUES = {
    # booleans, errors
    "GL_FALSE": 0, "GL_TRUE": 1, "GL_NO_ERROR": 0,
    "GL_INVALID_ENUM": 0x0500, "GL_INVALID_VALUE": 0x0501, "GL_INVALID_OPERATION": 0x0502,
    "GL_STACK_OVERFLOW": 0x0503, "GL_STACK_UNDERFLOW": 0x0504, "GL_OUT_OF_MEMORY": 0x0505,
    # primitives
    "GL_POINTS": 0x0000, "GL_LINES": 0x0001, "GL_LINE_LOOP": 0x0002, "GL_LINE_STRIP": 0x0003,
    "GL_TRIANGLES": 0x0004, "GL_TRIANGLE_STRIP": 0x0005, "GL_TRIANGLE_FAN": 0x0006,
    "GL_QUADS": 0x0007, "GL_QUAD_STRIP": 0x0008, "GL_POLYGON": 0x0009,
    # depth functions
    "GL_NEVER": 0x0200, "GL_LESS": 0x0201, "GL_EQUAL": 0x0202, "GL_LEQUAL": 0x0203,
    "GL_GREATER": 0x0204, "GL_NOTEQUAL": 0x0205, "GL_GEQUAL": 0x0206, "GL_ALWAYS": 0x0207,
    # faces
    "GL_FRONT": 0x0404, "GL_BACK": 0x0405, "GL_FRONT_AND_BACK": 0x0408,
    "GL_CW": 0x0900, "GL_CCW": 0x0901,
    # state
    "GL_CURRENT_COLOR": 0x0B00, "GL_CURRENT_NORMAL": 0x0B02,
    "GL_POINT_SMOOTH": 0x0B10, "GL_LINE_SMOOTH": 0x0B20, "GL_POLYGON_SMOOTH": 0x0B41,
    "GL_LIST_MODE": 0x0B30, "GL_MAX_LIST_NESTING": 0x0B31, "GL_LIST_BASE": 0x0B32,
    "GL_LIST_INDEX": 0x0B33, "GL_CULL_FACE": 0x0B44, "GL_CULL_FACE_MODE": 0x0B45,
    "GL_FRONT_FACE": 0x0B46, "GL_LIGHTING": 0x0B50, "GL_LIGHT_MODEL_LOCAL_VIEWER": 0x0B51,
    "GL_LIGHT_MODEL_TWO_SIDE": 0x0B52, "GL_LIGHT_MODEL_AMBIENT": 0x0B53,
    "GL_SHADE_MODEL": 0x0B54, "GL_COLOR_MATERIAL_FACE": 0x0B55,
    "GL_COLOR_MATERIAL_PARAMETER": 0x0B56, "GL_COLOR_MATERIAL": 0x0B57, "GL_FOG": 0x0B60,
    "GL_DEPTH_RANGE": 0x0B70, "GL_DEPTH_TEST": 0x0B71, "GL_DEPTH_WRITEMASK": 0x0B72,
    "GL_DEPTH_CLEAR_VALUE": 0x0B73, "GL_DEPTH_FUNC": 0x0B74, "GL_STENCIL_TEST": 0x0B90,
    "GL_MATRIX_MODE": 0x0BA0, "GL_NORMALIZE": 0x0BA1, "GL_VIEWPORT": 0x0BA2,
    "GL_MODELVIEW_STACK_DEPTH": 0x0BA3, "GL_PROJECTION_STACK_DEPTH": 0x0BA4,
    "GL_TEXTURE_STACK_DEPTH": 0x0BA5, "GL_MODELVIEW_MATRIX": 0x0BA6,
    "GL_PROJECTION_MATRIX": 0x0BA7, "GL_TEXTURE_MATRIX": 0x0BA8, "GL_ALPHA_TEST": 0x0BC0,
    "GL_DITHER": 0x0BD0, "GL_BLEND": 0x0BE2, "GL_SCISSOR_TEST": 0x0C11,
    "GL_COLOR_CLEAR_VALUE": 0x0C22, "GL_AUTO_NORMAL": 0x0D80,
    "GL_MAX_LIGHTS": 0x0D31, "GL_MAX_MODELVIEW_STACK_DEPTH": 0x0D36,
    "GL_MAX_PROJECTION_STACK_DEPTH": 0x0D38, "GL_MAX_TEXTURE_STACK_DEPTH": 0x0D39,
    "GL_MAX_VIEWPORT_DIMS": 0x0D3A, "GL_TEXTURE_2D": 0x0DE1,
    "GL_DONT_CARE": 0x1100, "GL_FASTEST": 0x1101, "GL_NICEST": 0x1102,
    # lights and materials
    "GL_AMBIENT": 0x1200, "GL_DIFFUSE": 0x1201, "GL_SPECULAR": 0x1202, "GL_POSITION": 0x1203,
    "GL_SPOT_DIRECTION": 0x1204, "GL_SPOT_EXPONENT": 0x1205, "GL_SPOT_CUTOFF": 0x1206,
    "GL_CONSTANT_ATTENUATION": 0x1207, "GL_LINEAR_ATTENUATION": 0x1208,
    "GL_QUADRATIC_ATTENUATION": 0x1209, "GL_EMISSION": 0x1600, "GL_SHININESS": 0x1601,
    "GL_AMBIENT_AND_DIFFUSE": 0x1602, "GL_COLOR_INDEXES": 0x1603,
    "GL_LIGHT_MODEL_COLOR_CONTROL": 0x81F8, "GL_SINGLE_COLOR": 0x81F9,
    "GL_SEPARATE_SPECULAR_COLOR": 0x81FA, "GL_RESCALE_NORMAL": 0x803A,
    # display lists
    "GL_COMPILE": 0x1300, "GL_COMPILE_AND_EXECUTE": 0x1301,
    # types
    "GL_BYTE": 0x1400, "GL_UNSIGNED_BYTE": 0x1401, "GL_SHORT": 0x1402,
    "GL_UNSIGNED_SHORT": 0x1403, "GL_INT": 0x1404, "GL_UNSIGNED_INT": 0x1405,
    "GL_FLOAT": 0x1406, "GL_2_BYTES": 0x1407, "GL_3_BYTES": 0x1408, "GL_4_BYTES": 0x1409,
    "GL_DOUBLE": 0x140A,
    # matrices
    "GL_MODELVIEW": 0x1700, "GL_PROJECTION": 0x1701, "GL_TEXTURE": 0x1702,
    # pixels
    "GL_COLOR": 0x1800, "GL_DEPTH": 0x1801, "GL_DEPTH_COMPONENT": 0x1902, "GL_RED": 0x1903,
    "GL_GREEN": 0x1904, "GL_BLUE": 0x1905, "GL_ALPHA": 0x1906, "GL_RGB": 0x1907,
    "GL_RGBA": 0x1908, "GL_LUMINANCE": 0x1909, "GL_BGR": 0x80E0, "GL_BGRA": 0x80E1,
    # shading
    "GL_FLAT": 0x1D00, "GL_SMOOTH": 0x1D01,
    # strings
    "GL_VENDOR": 0x1F00, "GL_RENDERER": 0x1F01, "GL_VERSION": 0x1F02, "GL_EXTENSIONS": 0x1F03,
    # buffers
    "GL_DEPTH_BUFFER_BIT": 0x00000100, "GL_ACCUM_BUFFER_BIT": 0x00000200,
    "GL_STENCIL_BUFFER_BIT": 0x00000400, "GL_COLOR_BUFFER_BIT": 0x00004000,
    # client arrays
    "GL_VERTEX_ARRAY": 0x8074, "GL_NORMAL_ARRAY": 0x8075, "GL_COLOR_ARRAY": 0x8076,
    "GL_INDEX_ARRAY": 0x8077, "GL_TEXTURE_COORD_ARRAY": 0x8078,
    "GL_POLYGON_OFFSET_FILL": 0x8037, "GL_MULTISAMPLE": 0x809D,
    # polygon modes, pixel storage
    "GL_POINT": 0x1B00, "GL_LINE": 0x1B01, "GL_FILL": 0x1B02,
    "GL_PACK_ALIGNMENT": 0x0D05, "GL_UNPACK_ALIGNMENT": 0x0CF5,
    "GL_PACK_ROW_LENGTH": 0x0D02, "GL_UNPACK_ROW_LENGTH": 0x0CF2,
    # GLU
    "GLU_SMOOTH": 100000, "GLU_FLAT": 100001, "GLU_NONE": 100002,
    "GLU_POINT": 100010, "GLU_LINE": 100011, "GLU_FILL": 100012, "GLU_SILHOUETTE": 100013,
    "GLU_OUTSIDE": 100020, "GLU_INSIDE": 100021,
}
_VALUES.update({f"GL_LIGHT{i}": 0x4000 + i for i in range(8)})
# then every other enumerant of GL 1.0-1.5, GLU and GLUT that PyOpenGL exports (the names
# above come first, so that name_of prefers them where two names share a value)
for _block in (_enumerants.GL, _enumerants.GLU, _enumerants.GLUT):
    for _item in _block.split():
        _name, _, _value = _item.partition("=")
        _VALUES.setdefault(_name, int(_value, 16))

NAMES: dict[str, GLenum] = {k: GLenum(v, k) for k, v in _VALUES.items()}
globals().update(NAMES)
__all__ = list(NAMES)


def name_of(value: int, prefix: str = "GL_") -> str:
    """The name of an enumerant value (the first match), or its hex form."""
    for k, v in NAMES.items():
        if v == value and k.startswith(prefix) and k not in ("GL_FALSE", "GL_TRUE", "GL_POINTS",
                                                              "GL_NO_ERROR"):
            return k
    return hex(int(value))


def _stub() -> str:
    """The text of constants.pyi, the type stub that declares every name (for mypy)."""
    head = ['"""Type stub of phong.gl.constants, whose names are made from a table at import.',
            "", "Generated by `python -m phong.gl.constants > src/phong/gl/constants.pyi`",
            '(tests/test_typing.py checks that it is current)."""', "",
            "class GLenum(int):", "    name: str",
            "    def __new__(cls, value: int, name: str) -> GLenum: ...", "",
            "NAMES: dict[str, GLenum]", "",
            "def name_of(value: int, prefix: str = ...) -> str: ...",
            "def _stub() -> str: ...", ""]
    return "\n".join(head + [f"{k}: GLenum" for k in NAMES]) + "\n"


if __name__ == "__main__":
    print(_stub(), end="")
