"""glTF binary (.glb) export of rigs with their skinned bodies and their actions, through Blender's own
glTF exporter (io_scene_gltf2), with options chosen so that the file holds the dance exactly.

Why these options:
- one key per frame of the range (frame step 1, no "optimize animation size"): a dance is keyed at
  every frame, so a key per frame loses nothing and needs no interpolation choice in the reader;
- force_sampling: whether sampled or read from the F-curves, a bone's glTF rotation is a quaternion in
  its parent's space; see `SAMPLING` for the measured choice;
- no "export all armature actions": with one armature in the file, Blender 3.4 would add every
  armature action of the .blend (the other dancers' dances) to it;
- frame range = the given range (the song's); the exporter writes frame f at f / render.fps seconds,
  which pure/glb_times.retime turns into song seconds (the first frame at 0, fps_base honoured);
- no cameras, lights, extras, morph targets; the skinned meshes' materials as Blender exports them.
"""

import bpy

from ..pure import glb_times

# Sample every frame. Not sampling (reading the F-curve keys) is about six times faster but, measured
# in Blender 3.4.1 on the dancers (Euler bones), gives wrong poses (skinning matrices off by more than 1).
SAMPLING = True


def exporter_options(path):
    return dict(
        filepath=path,
        export_format='GLB',
        use_selection=True,
        export_animations=True,
        export_frame_range=True,
        export_frame_step=1,
        export_force_sampling=SAMPLING,
        export_nla_strips=True,
        export_anim_single_armature=False,
        export_optimize_animation_size=False,
        export_current_frame=False,
        export_def_bones=False,
        export_skins=True,
        export_morph=False,
        export_cameras=False,
        export_lights=False,
        export_extras=False,
        export_apply=False,
        export_yup=True,
        will_save_settings=False,
    )


def check_available():
    if not hasattr(bpy.ops.export_scene, "gltf"):
        raise ValueError("Blender's glTF exporter (add-on io_scene_gltf2) is not enabled")


def run_exporter(path, frame_start):
    """Call the exporter on the current selection, then put the key times in song seconds (frame_start
    at time 0); a failure becomes ValueError naming `path`."""
    try:
        result = bpy.ops.export_scene.gltf(**exporter_options(path))
    except RuntimeError as error:  # operator errors arrive as RuntimeError
        raise ValueError(f"{path}: the glTF exporter failed: {error}") from error
    if 'FINISHED' not in result:
        raise ValueError(f"{path}: the glTF exporter did not finish ({', '.join(sorted(result))})")
    render = bpy.context.scene.render
    glb_times.retime(path, render.fps, render.fps / render.fps_base, frame_start)
