"""Pictures that teach: comparison sheets, scanline profiles, the equation's terms apart,
a per-pixel probe.

`compare` (one scene under several shading models, specular forms, interpolations,
methods), `profile` (pixels along a line under several shading models: Mach bands), `terms`
(each term of the equation as an image, and their sum), `probe` (one pixel: its surface,
each light's quantities and terms), `overlay` (wireframe, normals, lights drawn over a
render), `show` (images side by side, labelled). All of them
render with `phong.render`'s pipeline: no second renderer.
"""

from phong.pictures.compare import compare
from phong.pictures.overlays import overlay
from phong.pictures.probe import Probe, probe
from phong.pictures.profile import Profile, profile
from phong.pictures.sheet import Sheet, show
from phong.pictures.terms import Terms, terms

__all__ = ["Probe", "Profile", "Sheet", "Terms", "compare", "overlay", "probe", "profile", "show",
           "terms"]
