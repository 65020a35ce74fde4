"""Reading mesh files: OBJ with MTL materials, PLY, STL, OFF, glTF/GLB."""

from phong.io.meshfiles import SUPPORTED_EXTENSIONS, MeshPart, load_mesh_file

__all__ = ["SUPPORTED_EXTENSIONS", "MeshPart", "load_mesh_file"]
