"""Mesa's llvmpipe through PyOpenGL + OSMesa: the peer every benchmark compares with.

Needs Debian's libosmesa6 and PyPI's PyOpenGL; PYOPENGL_PLATFORM=osmesa is set here,
before OpenGL is imported. Draws the same triangles, normals and lights as phong does:
fixed-function GL_SMOOTH (Gouraud, per-vertex lighting) or a GLSL program that lights
per pixel (Blinn-Phong, like phong's "phong" shading model).
"""

from __future__ import annotations

import os
import time

import numpy as np

os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")


def available() -> str | None:
    """None if Mesa can be used, else the reason."""
    try:
        from OpenGL import GL, osmesa  # noqa: F401
    except Exception as e:  # ImportError, or the library is missing
        return f"PyOpenGL/OSMesa unavailable: {e}"
    return None


PIXEL_VS = """
#version 120
varying vec3 p; varying vec3 n;
void main() {
    p = vec3(gl_ModelViewMatrix * gl_Vertex);
    n = gl_NormalMatrix * gl_Normal;
    gl_Position = ftransform();
}
"""

PIXEL_FS = """
#version 120
varying vec3 p; varying vec3 n;
uniform int n_lights;
void main() {
    vec3 N = normalize(n);
    vec4 c = gl_FrontLightModelProduct.sceneColor;
    for (int i = 0; i < 8; i++) {
        if (i >= n_lights) break;
        vec3 L = gl_LightSource[i].position.xyz - p * gl_LightSource[i].position.w;
        float d = length(L); L /= d;
        float att = gl_LightSource[i].position.w == 0.0 ? 1.0 :
            1.0 / (gl_LightSource[i].constantAttenuation + gl_LightSource[i].linearAttenuation * d
                   + gl_LightSource[i].quadraticAttenuation * d * d);
        float ndl = dot(N, L);
        vec4 t = gl_FrontLightProduct[i].ambient;
        if (ndl > 0.0) {
            vec3 H = normalize(L + vec3(0.0, 0.0, 1.0));
            float s = pow(max(dot(N, H), 0.0), gl_FrontMaterial.shininess);
            t += ndl * gl_FrontLightProduct[i].diffuse + s * gl_FrontLightProduct[i].specular;
        }
        c += att * t;
    }
    gl_FragColor = clamp(c, 0.0, 1.0);
}
"""


class MesaRenderer:
    """One OSMesa context of a fixed size, with a scene uploaded as client arrays."""

    def __init__(self, width: int, height: int):
        from OpenGL import GL, osmesa

        self.GL = GL
        attrs = [osmesa.OSMESA_FORMAT, GL.GL_RGBA, osmesa.OSMESA_DEPTH_BITS, 24,
                 osmesa.OSMESA_PROFILE, osmesa.OSMESA_COMPAT_PROFILE, 0]
        self.ctx = osmesa.OSMesaCreateContextAttribs(attrs, None)
        self.buf = (GL.GLubyte * (width * height * 4))()
        if not osmesa.OSMesaMakeCurrent(self.ctx, self.buf, GL.GL_UNSIGNED_BYTE, width, height):
            raise RuntimeError("OSMesaMakeCurrent failed")
        self.width, self.height = width, height
        self.renderer = GL.glGetString(GL.GL_RENDERER).decode()
        self.program = None

    def close(self) -> None:
        from OpenGL import osmesa

        osmesa.OSMesaDestroyContext(self.ctx)

    def setup(self, scene, shading: str) -> None:
        """Upload the scene (phong.Scene) with its camera, lights and first material."""
        from phong.scene.mesh import mesh_with_normals

        GL = self.GL
        GL.glViewport(0, 0, self.width, self.height)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glClearColor(0, 0, 0, 1)
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadMatrixd(scene.camera.clip_from_view(self.width / self.height).T)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        view = scene.camera.view_from_world()
        GL.glLoadIdentity()
        GL.glEnable(GL.GL_LIGHTING)
        GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (*scene.light_model.ambient, 1.0))
        for i, li in enumerate(scene.lights[:8]):
            light = GL.GL_LIGHT0 + i
            GL.glEnable(light)
            frame = view if li.space == "world" else np.eye(4)  # view: a headlight
            GL.glLightfv(light, GL.GL_POSITION, frame @ li.position4())
            GL.glLightfv(light, GL.GL_AMBIENT, (*li.ambient, 1.0))
            GL.glLightfv(light, GL.GL_DIFFUSE, (*li.diffuse, 1.0))
            GL.glLightfv(light, GL.GL_SPECULAR, (*li.specular, 1.0))
            for pname, k in zip((GL.GL_CONSTANT_ATTENUATION, GL.GL_LINEAR_ATTENUATION,
                                 GL.GL_QUADRATIC_ATTENUATION), li.attenuation, strict=True):
                GL.glLightf(light, pname, k)
        self.n_lights = min(len(scene.lights), 8)
        mats = scene.objects[0].material
        GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_AMBIENT, (*mats.ambient, 1.0))
        GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_DIFFUSE, (*mats.diffuse, 1.0))
        GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR, (*mats.specular, 1.0))
        GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, min(mats.shininess, 128.0))
        GL.glShadeModel(GL.GL_FLAT if shading == "flat" else GL.GL_SMOOTH)
        # one vertex/normal array in view space (objects pre-transformed, modelview = I)
        pos, nrm, faces, base = [], [], [], 0
        for obj in scene.objects:
            m = mesh_with_normals(obj.mesh, obj.crease_angle)
            mv = view @ obj.transform
            pos.append(m.positions @ mv[:3, :3].T + mv[:3, 3])
            nrm.append(m.normals @ np.linalg.inv(mv[:3, :3]))
            faces.append(m.faces + base)
            base += m.positions.shape[0]
        self.pos = np.ascontiguousarray(np.concatenate(pos), dtype=np.float32)
        self.nrm = np.ascontiguousarray(np.concatenate(nrm), dtype=np.float32)
        self.faces = np.ascontiguousarray(np.concatenate(faces), dtype=np.uint32)
        GL.glEnable(GL.GL_NORMALIZE)
        GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
        GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
        GL.glVertexPointer(3, GL.GL_FLOAT, 0, self.pos)
        GL.glNormalPointer(GL.GL_FLOAT, 0, self.nrm)
        if shading == "phong":
            from OpenGL.GL import shaders

            self.program = shaders.compileProgram(
                shaders.compileShader(PIXEL_VS, GL.GL_VERTEX_SHADER),
                shaders.compileShader(PIXEL_FS, GL.GL_FRAGMENT_SHADER))
            GL.glUseProgram(self.program)
            GL.glUniform1i(GL.glGetUniformLocation(self.program, "n_lights"), self.n_lights)
        else:
            GL.glUseProgram(0)

    def draw(self) -> None:
        GL = self.GL
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        GL.glDrawElements(GL.GL_TRIANGLES, self.faces.size, GL.GL_UNSIGNED_INT, self.faces)
        GL.glFinish()

    def image(self) -> np.ndarray:
        """(H, W, 3) uint8, top row first."""
        a = np.frombuffer(self.buf, dtype=np.uint8).reshape(self.height, self.width, 4)
        return a[::-1, :, :3].copy()

    def time(self, repeats: int) -> float:
        """Median ms per frame."""
        self.draw()
        ts = []
        for _ in range(repeats):
            t = time.perf_counter()
            self.draw()
            ts.append(time.perf_counter() - t)
        return 1000.0 * float(np.median(ts))
