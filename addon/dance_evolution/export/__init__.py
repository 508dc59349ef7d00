"""Exporting dances for other programs: glTF binary (.glb) and FBX, with the song's length of animation.

Public API (all validate everything first and raise ValueError naming the file or object; a failed
export leaves any earlier file whole and the scene as it was, selection and frame included):
- export_glb(objects, path, frame_start, frame_end, with_bodies=True) -> path
  one .glb with every given object; an armature brings its skinned meshes along (with_bodies)
- export_fbx(rig, path, frame_start, frame_end, with_bodies=True) -> path   one rig per FBX file
- export_dancers(scene, directory, numbers=(1, 2, 3, 4, 5), formats=("glb", "fbx")) -> [paths]
  the dancers with their bodies over the scene's frame range (the song's): one .glb with all the chosen
  dancers, one .fbx per dancer; every file is written before any is renamed into place;
  export_dancers_steps: the same as steps (pure/steps.py), for a job the window stays alive in
- skinned_meshes(rig) -> the mesh objects an Armature modifier binds to `rig`
- dancer_file_names(numbers, formats) -> the file names export_dancers writes

Where: bodies.py (what goes along), checks.py (every check first), exports.py (the three exports),
context.py (the scene put back), gltf.py and fbx.py (each exporter's options).

Times: in the .glb, song seconds (the range's first frame, frame 1 for a song, at 0: pure/glb_times.py); in
the FBX, frame f at f / fps with the take spanning the range (Blender's FBX exporter).
"""

from .bodies import skinned_meshes
from .checks import FORMATS, dancer_file_names
from .exports import export_dancers, export_dancers_steps, export_fbx, export_glb

__all__ = ["FORMATS", "dancer_file_names", "export_dancers", "export_dancers_steps", "export_fbx", "export_glb",
           "skinned_meshes"]
