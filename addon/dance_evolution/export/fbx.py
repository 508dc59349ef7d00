"""FBX export of one rig with its skinned bodies and its action, through Blender's FBX exporter.

One file per rig: FBX of several rigs whose bones share names collapses their channels into one rig's
(measured: assimp then sees 17 channels, not 85). Options:
- bake the animation at every frame of the given range with no simplification (simplify factor 0), so
  each frame's pose is a key; force start/end keys, so the duration is the range even if a bone rests;
- only the active action (not every action of the .blend, not NLA strips);
- no leaf bones (engines would see extra "_end" bones that no channel drives);
- armature and meshes only (no camera, light, the number plate is not selected anyway).
Times: song seconds, the range's first frame at 0 as in the .glb (pure/fbx_times.retime rewrites the
exporter's f / fps; fps = render.fps / fps_base), the take spanning the range.
"""

import bpy

from ..pure import fbx_times


def exporter_options(path):
    return dict(
        filepath=path,
        use_selection=True,
        object_types={'ARMATURE', 'MESH'},
        add_leaf_bones=False,
        bake_anim=True,
        bake_anim_use_all_bones=True,
        bake_anim_use_nla_strips=False,
        bake_anim_use_all_actions=False,
        bake_anim_force_startend_keying=True,
        bake_anim_step=1.0,
        bake_anim_simplify_factor=0.0,
        use_mesh_modifiers=False,  # the Armature modifier would bake the current pose into the mesh
        use_armature_deform_only=False,
        path_mode='AUTO',
        embed_textures=False,
        axis_forward='-Z',
        axis_up='Y',
    )


def check_available():
    if not hasattr(bpy.ops.export_scene, "fbx"):
        raise ValueError("Blender's FBX exporter (add-on io_scene_fbx) is not enabled")


def run_exporter(path, frame_start):
    """Call the exporter on the current selection, then put the times in song seconds (frame_start at
    time 0); a failure becomes ValueError naming `path`."""
    try:
        result = bpy.ops.export_scene.fbx(**exporter_options(path))
    except RuntimeError as error:
        raise ValueError(f"{path}: the FBX exporter failed: {error}") from error
    if 'FINISHED' not in result:
        raise ValueError(f"{path}: the FBX exporter did not finish ({', '.join(sorted(result))})")
    render = bpy.context.scene.render
    fbx_times.retime(path, render.fps / render.fps_base, frame_start)
