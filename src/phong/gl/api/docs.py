"""One line of what each implemented phong.gl command does, in GL's terms; phong.gl's
__init__ puts it first in the command's docstring as "name(params): line" (help() shows
GL's signature above it). Commands that draw nothing carry their own (`undrawn`,
`phong.gl.glut`). Keys are names or patterns (glColor3f ... glColor4usv share one)."""

from __future__ import annotations

import re

DOCS: dict[str, str] = {
    "glBegin": "start a primitive of mode (GL_TRIANGLES, GL_QUADS, GL_POLYGON, ...) "
               "(GL 2.1 §2.6.1)",
    "glEnd": "end the primitive: its vertices are lit, transformed and queued (GL 2.1 §2.6.1)",
    r"glVertex[234](f|d|i|s)v?": "specify a vertex with the current normal and colour "
                                 "(GL 2.1 §2.7)",
    r"glNormal3(f|d|i|s|b)v?": "set the current normal (GL 2.1 §2.7)",
    r"glColor[34](f|d|i|s|b|ub|us|ui)v?": "set the current colour; integers map to [0, 1] or "
                                          "[-1, 1] (GL 2.1 §2.7, table 2.9)",
    r"glTexCoord[1234](f|d|i|s)v?": "set the current texture coordinates (s, t, r, q); t = r "
                                    "= 0 and q = 1 where not given (GL 2.1 §2.7)",
    "glGenTextures": "make n unused texture names (GL 2.1 §3.8.12)",
    "glDeleteTextures": "delete texture objects; a bound one leaves texture 0 bound to its "
                        "target (GL 2.1 §3.8.12)",
    "glIsTexture": "whether a name names a texture object (GL 2.1 §6.1.12)",
    "glBindTexture": "bind a texture object to GL_TEXTURE_2D or GL_TEXTURE_CUBE_MAP, making "
                     "it on first use (GL 2.1 §3.8.12)",
    "glTexImage2D": "specify a level of the bound 2D texture, or of a face of the bound cube "
                    "map, from client memory, unpacked as glPixelStore says (GL 2.1 §3.8.1)",
    "glTexSubImage2D": "replace a rectangle of a level of the bound 2D texture or cube-map "
                       "face (GL 2.1 §3.8.2)",
    r"glTexParameter[if]v?": "set the bound texture's filters, wraps or levels "
                             "(GL 2.1 §3.8.4)",
    r"glGetTexParameter[if]v": "a parameter of the bound texture (GL 2.1 §6.1.3)",
    r"glTexEnv[if]v?": "set the texture environment: GL_MODULATE, GL_DECAL, GL_REPLACE, "
                       "GL_BLEND (with GL_TEXTURE_ENV_COLOR), GL_ADD (GL 2.1 §3.8.13)",
    r"glGetTexEnv[if]v": "a parameter of the texture environment (GL 2.1 §6.1.3)",
    r"glTexGen[ifd]v?": "set how a texture coordinate is generated: GL_OBJECT_LINEAR, "
                        "GL_EYE_LINEAR, GL_SPHERE_MAP, ... (GL 2.1 §2.11.4)",
    r"glGetTexGen[ifd]v": "a parameter of texture coordinate generation (GL 2.1 §6.1.3)",
    "glTexCoordPointer": "define the texture coordinate array (GL 2.1 §2.8)",
    "gluBuild2DMipmaps": "scale an image to powers of two and specify every mip level of the "
                         "bound 2D texture or cube-map face, as libGLU does (GLU 1.3 §3.2)",
    r"glEdgeFlagv?": "set the edge flag (it only matters to polygons drawn as lines) "
                     "(GL 2.1 §2.6.2)",
    r"glRect(f|d|i|s)v?": "draw the rectangle (x1, y1)-(x2, y2) at z = 0 as a polygon "
                          "(GL 2.1 §2.10)",
    "glEnable": "turn a capability on (GL_LIGHTING, GL_DEPTH_TEST, GL_LIGHTi, ...) "
                "(GL 2.1 §2.11.4)",
    "glDisable": "turn a capability off (GL 2.1 §2.11.4)",
    "glIsEnabled": "whether a capability is on: GL_TRUE or GL_FALSE (GL 2.1 §6.1.1)",
    "glShadeModel": "choose GL_SMOOTH (Gouraud) or GL_FLAT (the provoking vertex's colour) "
                    "shading (GL 2.1 §2.14.7)",
    "glCullFace": "choose which faces culling discards: GL_FRONT, GL_BACK, GL_FRONT_AND_BACK "
                  "(GL 2.1 §3.5.1)",
    "glFrontFace": "choose the winding of front faces: GL_CCW or GL_CW (GL 2.1 §2.14.1)",
    "glDepthFunc": "choose the depth test's comparison, GL_NEVER ... GL_ALWAYS "
                   "(GL 2.1 §4.1.6)",
    "glDepthMask": "enable or disable writes to the depth buffer (GL 2.1 §4.2.2)",
    "glDepthRange": "map normalized depth [-1, 1] to window depth [n, f] (GL 2.1 §2.11.1)",
    "glViewport": "map normalized device coordinates to the window rectangle "
                  "(GL 2.1 §2.11.1)",
    "glScissor": "set the scissor box that GL_SCISSOR_TEST keeps drawing and clears inside "
                 "(GL 2.1 §4.1.2)",
    "glPolygonOffset": "set the depth offset m·factor + r·units of offset polygons "
                       "(GL 2.1 §3.5.5)",
    "glPolygonMode": "set how front and back polygons are drawn: filled, as their edges or "
                     "as their vertices (GL 2.1 §3.5.4)",
    "glHint": "give an implementation hint (accepted) (GL 2.1 §5.6)",
    "glLineWidth": "set the width of lines, in whole pixels when drawn (GL 2.1 §3.4)",
    "glPointSize": "set the size of points, in whole pixels when drawn (GL 2.1 §3.3)",
    "glLineStipple": "set the line stipple: factor and 16-bit pattern, drawn with "
                     "GL_LINE_STIPPLE (GL 2.1 §3.4.2)",
    "glBlendFunc": "set the blend factors (blending itself warns when enabled) "
                   "(GL 2.1 §4.1.8)",
    "glColorMask": "enable or disable writes of each colour channel (GL 2.1 §4.2.2)",
    r"glPixelStore[if]": "set how pixels are packed into or unpacked from client memory "
                         "(GL 2.1 §3.6.1)",
    "glClearColor": "set the colour glClear fills the colour buffer with (GL 2.1 §4.2.3)",
    r"glClearDepthf?": "set the depth glClear fills the depth buffer with (GL 2.1 §4.2.3)",
    "glClear": "fill the buffers of mask (GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT) with "
               "their clear values (GL 2.1 §4.2.3)",
    "glFinish": "finish drawing: the queued primitives are rasterized (GL 2.1 §5.5)",
    "glFlush": "flush drawing: the queued primitives are rasterized (GL 2.1 §5.5)",
    "glReadPixels": "read a rectangle of the framebuffer into client memory, bottom row "
                    "first (GL 2.1 §4.3.2)",
    "glGetError": "the first error recorded since the last call, then clear it "
                  "(GL 2.1 §2.5)",
    "glGetString": "GL_VENDOR, GL_RENDERER, GL_VERSION or GL_EXTENSIONS as bytes "
                   "(GL 2.1 §6.1.11)",
    r"glGet(Boolean|Integer|Float|Double)v?": "the value of a state variable (GL 2.1 §6.1.2)",
    r"glGetLight[fi]v": "a parameter of light source GL_LIGHTi (GL 2.1 §6.1.3)",
    r"glGetMaterial[fi]v": "a material parameter of the front or back face (GL 2.1 §6.1.3)",
    r"glLight[fi]v?": "set a parameter of light source GL_LIGHTi (GL 2.1 §2.14.1)",
    r"glLightModel[fi]v?": "set a parameter of the lighting model (GL 2.1 §2.14.1)",
    r"glMaterial[fi]v?": "set a material parameter of the front, back or both faces "
                         "(GL 2.1 §2.14.1)",
    "glColorMaterial": "choose the material parameters that track the current colour "
                       "(GL 2.1 §2.14.3)",
    "glMatrixMode": "choose the matrix stack the matrix commands act on (GL 2.1 §2.11.2)",
    "glLoadIdentity": "replace the current matrix by the identity (GL 2.1 §2.11.2)",
    r"glLoadMatrix[fd]": "replace the current matrix by m, column-major (GL 2.1 §2.11.2)",
    r"glMultMatrix[fd]": "multiply the current matrix by m, column-major, on the right "
                         "(GL 2.1 §2.11.2)",
    r"glLoadTransposeMatrix[fd]": "replace the current matrix by m, row-major "
                                  "(GL 2.1 §2.11.2)",
    r"glMultTransposeMatrix[fd]": "multiply the current matrix by m, row-major, on the "
                                  "right (GL 2.1 §2.11.2)",
    r"glTranslate[fd]": "multiply the current matrix by a translation (GL 2.1 §2.11.2)",
    r"glRotate[fd]": "multiply the current matrix by a rotation of angle degrees about "
                     "(x, y, z) (GL 2.1 §2.11.2)",
    r"glScale[fd]": "multiply the current matrix by a scaling (GL 2.1 §2.11.2)",
    "glPushMatrix": "push a copy of the current matrix on its stack (GL 2.1 §2.11.2)",
    "glPopMatrix": "pop the current matrix stack (GL 2.1 §2.11.2)",
    "glFrustum": "multiply the current matrix by a perspective projection (GL 2.1 §2.11.2)",
    "glOrtho": "multiply the current matrix by an orthographic projection (GL 2.1 §2.11.2)",
    "glPushAttrib": "push the state groups of mask on the attribute stack (GL 2.1 §6.1.14)",
    "glPopAttrib": "restore the state groups of the last glPushAttrib (GL 2.1 §6.1.14)",
    "glPushClientAttrib": "push the client arrays' state on the client attribute stack "
                          "(GL 2.1 §6.1.14)",
    "glPopClientAttrib": "restore the client state of the last glPushClientAttrib "
                         "(GL 2.1 §6.1.14)",
    "glEnableClientState": "enable a client array: vertices, normals, colours or texture "
                           "coordinates (GL 2.1 §2.8)",
    "glDisableClientState": "disable a client array (GL 2.1 §2.8)",
    "glVertexPointer": "define the vertex array (GL 2.1 §2.8)",
    "glNormalPointer": "define the normal array (GL 2.1 §2.8)",
    "glColorPointer": "define the colour array (GL 2.1 §2.8)",
    "glInterleavedArrays": "define and enable the arrays of one interleaved block "
                           "(GL 2.1 §2.8)",
    "glGetPointerv": "the client memory an array pointer was given (GL 2.1 §6.1.11)",
    "glArrayElement": "specify vertex i of the enabled arrays (GL 2.1 §2.8)",
    "glDrawArrays": "draw count vertices of the enabled arrays from first (GL 2.1 §2.8)",
    "glDrawElements": "draw the vertices of the enabled arrays that indices name "
                      "(GL 2.1 §2.8)",
    "glDrawRangeElements": "glDrawElements with indices in [start, end] (GL 2.1 §2.8)",
    "glMultiDrawArrays": "glDrawArrays for each (first, count) pair (GL 2.1 §2.8)",
    "glMultiDrawElements": "glDrawElements for each (count, indices) pair (GL 2.1 §2.8)",
    "glNewList": "start compiling display list `list` (GL_COMPILE or "
                 "GL_COMPILE_AND_EXECUTE) (GL 2.1 §5.4)",
    "glEndList": "end the display list being compiled (GL 2.1 §5.4)",
    "glCallList": "execute display list `list` (GL 2.1 §5.4)",
    "glCallLists": "execute the display lists named in lists, offset by glListBase "
                   "(GL 2.1 §5.4)",
    "glListBase": "set the offset glCallLists adds to each name (GL 2.1 §5.4)",
    "glGenLists": "reserve range consecutive unused display-list names; the first "
                  "(GL 2.1 §5.4)",
    "glDeleteLists": "delete range display lists from list on (GL 2.1 §5.4)",
    "glIsList": "whether list names a display list (GL 2.1 §6.1.12)",
    "gluPerspective": "multiply the current matrix by a perspective projection of fovy "
                      "degrees (GLU 1.3 §4.1)",
    "gluOrtho2D": "multiply the current matrix by a 2D orthographic projection "
                  "(GLU 1.3 §4.1)",
    "gluLookAt": "multiply the current matrix by a viewing transform from eye towards "
                 "center (GLU 1.3 §4.1)",
    "gluPickMatrix": "multiply the current matrix by a projection onto a picking region "
                     "(GLU 1.3 §4.2)",
    "gluProject": "map object coordinates to window coordinates; returns (x, y, z) "
                  "(GLU 1.3 §4.3)",
    r"gluUnProject4?": "map window coordinates to object coordinates; returns them "
                       "(GLU 1.3 §4.3)",
    "gluErrorString": "GLU's message for a GL or GLU error code, as bytes (GLU 1.3 §2.1)",
    "gluGetString": "GLU_VERSION or GLU_EXTENSIONS as bytes (GLU 1.3 §2.1)",
    "gluCheckExtension": "whether extName is in the extension string (GLU 1.3 §2.2)",
    "gluNewQuadric": "make a quadric object (GLU 1.3 §6.1)",
    "gluDeleteQuadric": "delete a quadric object (GLU 1.3 §6.1)",
    "gluQuadricNormals": "choose GLU_SMOOTH, GLU_FLAT or GLU_NONE normals for a quadric "
                         "(GLU 1.3 §6.3)",
    "gluQuadricOrientation": "choose whether a quadric's normals point GLU_OUTSIDE or "
                             "GLU_INSIDE (GLU 1.3 §6.3)",
    "gluQuadricDrawStyle": "choose a quadric's draw style (phong.gl fills it) (GLU 1.3 §6.3)",
    "gluQuadricTexture": "choose whether a quadric has texture coordinates (GLU 1.3 §6.3)",
    "gluQuadricCallback": "set a quadric's error callback (GLU 1.3 §6.2)",
    "gluSphere": "draw a sphere of radius about the origin (GLU 1.3 §6.4)",
    "gluCylinder": "draw a cylinder (or cone) along +z (GLU 1.3 §6.5)",
    "gluDisk": "draw a disk in the z = 0 plane (GLU 1.3 §6.6)",
    "gluPartialDisk": "draw a sector of a disk in the z = 0 plane (GLU 1.3 §6.7)",
    "glutSolidSphere": "draw a solid sphere (freeglut's geometry)",
    "glutSolidCube": "draw a solid cube (freeglut's geometry)",
    "glutSolidCone": "draw a solid cone (freeglut's geometry)",
    "glutSolidTorus": "draw a solid torus (freeglut's geometry)",
    "glutSolidCylinder": "draw a solid cylinder (freeglut's geometry)",
    "glutSolidTeapot": "draw the solid Utah teapot (freeglut's geometry)",
    "glutSolidTetrahedron": "draw a solid regular tetrahedron of circumradius 1, flat "
                            "(freeglut's geometry)",
    "glutSolidOctahedron": "draw a solid regular octahedron of circumradius 1, flat "
                           "(freeglut's geometry)",
    "glutSolidIcosahedron": "draw a solid regular icosahedron of circumradius 1, flat "
                            "(freeglut's geometry)",
    "glutSolidDodecahedron": "draw a solid regular dodecahedron of circumradius sqrt(3), "
                             "flat (freeglut's geometry)",
    "glutSolidRhombicDodecahedron": "draw a solid rhombic dodecahedron between z = -1 and "
                                    "1, flat (freeglut's geometry)",
    "glutSolidSierpinskiSponge": "draw 4^num_levels tetrahedra of a Sierpinski "
                                 "tetrahedron about offset, circumradius scale, flat "
                                 "(freeglut's geometry)",
    "glutWireSphere": "draw a wire sphere: slices and stacks as lines (freeglut's geometry)",
    "glutWireCube": "draw a wire cube: its faces' outlines (freeglut's geometry)",
    "glutWireCone": "draw a wire cone: slices and stacks as lines (freeglut's geometry)",
    "glutWireTorus": "draw a wire torus: rings and sides as line loops (freeglut's geometry)",
    "glutWireCylinder": "draw a wire cylinder: slices and stacks as lines (freeglut's "
                        "geometry)",
    "glutWireTeapot": "draw the wire Utah teapot: its patches' lines (freeglut's geometry)",
    "glutWire(Tetrahedron|Octahedron|Icosahedron|Dodecahedron|RhombicDodecahedron)":
        "draw a wire polyhedron: its faces' outlines (freeglut's geometry)",
    "glutWireSierpinskiSponge": "draw a Sierpinski tetrahedron's faces as outlines "
                                "(freeglut's geometry)",
    "glutBitmapCharacter": "draw a character of a bitmap font at the raster position and "
                           "move it by the advance (glBitmap; gl/glut/fonts.py's glyphs)",
    "glutBitmapString": "draw a string of a bitmap font at the raster position, a newline "
                        "going down one line (freeglut)",
    "glutBitmapWidth": "a bitmap font character's advance in pixels",
    "glutBitmapLength": "a string's width in pixels in a bitmap font (its longest line)",
    "glutBitmapHeight": "a bitmap font's line height in pixels (freeglut's)",
    "glutStrokeCharacter": "draw a stroke font character as lines in model space, then "
                           "translate by its advance",
    "glutStrokeString": "draw a string of a stroke font as lines, a newline going down one "
                        "line (freeglut)",
    "glutStrokeWidth": "a stroke font character's advance in model units",
    "glutStrokeLength": "a string's width in model units in a stroke font (its longest line)",
    "glutStrokeHeight": "a stroke font's height in model units: 152.38 (GLUT's Roman)",
    "glLight": "PyOpenGL's glLight: glLightfv for an array, glLightf for one number",
    "glRotate": "PyOpenGL's glRotate: glRotated(angle, x, y, z)",
    "glScale": "PyOpenGL's glScale: glScaled(x, y, z)",
    "glTranslate": "PyOpenGL's glTranslate: glTranslated(x, y, z)",
    "glTexCoord": "PyOpenGL's glTexCoord: glTexCoord2d(s, t)",
}


def one_line(name: str) -> str | None:
    """The description of command `name`, or None if the table has none."""
    if name in DOCS:
        return DOCS[name]
    for pattern, text in DOCS.items():
        if re.fullmatch(pattern, name):
            return text
    return None
