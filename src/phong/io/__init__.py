"""Files: reading meshes (OBJ with MTL materials, PLY, STL, OFF, glTF/GLB) and scene files;
writing outputs atomically (`phong.io.atomic`)."""

from phong.io.meshfiles import SUPPORTED_EXTENSIONS, MeshPart, load_mesh_file

__all__ = ["SUPPORTED_EXTENSIONS", "MeshPart", "load_mesh_file"]
