"""Renders one chunk of a shot's frames as PNG files, inside Blender (no add-on needed):

    blender -b --factory-startup SHOT.blend -t THREADS --python-exit-code 1 \
        --python farm/blender/render_chunk.py -- SHOT.blend FOLDER FIRST LAST

with the .blend's own camera, engine and resolution, into FOLDER/frame_NNNNNN.png (the runner gives a
private temporary folder and renames the frames into place once all are there). Exit codes: 0 done,
3 bad input (the .blend did not open, no camera), 4 a frame was not written. Errors are one line each,
"dancevo-farm-render: error: FILE: problem".
"""

import os
import sys

import bpy

PROGRAM = "dancevo-farm-render"
FRAME_PATTERN = "frame_######"  # plan.BLENDER_FRAME_PATTERN
BAD_INPUT, WRITE_FAILED = 3, 4


def fail(code, message):
    print(f"{PROGRAM}: error: {message}", file=sys.stderr)
    sys.stderr.flush()
    sys.exit(code)


def main():
    blend, folder, first, last = sys.argv[sys.argv.index("--") + 1:]
    first, last = int(first), int(last)
    if os.path.abspath(bpy.data.filepath or "") != os.path.abspath(blend):
        fail(BAD_INPUT, f"{blend}: Blender could not open it (see the lines above)")
    scene = bpy.context.scene
    if scene.camera is None:
        fail(BAD_INPUT, f"{blend}: the scene {scene.name!r} has no camera to render from")
    render = scene.render
    render.image_settings.file_format = 'PNG'
    render.image_settings.color_mode = 'RGB'
    render.image_settings.color_depth = '8'
    render.filepath = os.path.join(folder, FRAME_PATTERN)
    render.use_file_extension, render.use_overwrite, render.use_placeholder = True, True, False
    scene.frame_start, scene.frame_end, scene.frame_step = first, last, 1
    bpy.ops.render.render(animation=True)
    missing = [frame for frame in range(first, last + 1)
               if not os.path.isfile(os.path.join(folder, f"frame_{frame:06d}.png"))]
    if missing:
        fail(WRITE_FAILED, f"{folder}: Blender did not write frames {missing[0]}..{missing[-1]} "
                           f"({len(missing)} of {last - first + 1})")
    print(f"{PROGRAM}: rendered frames {first}..{last} of {blend} ({render.engine}, "
          f"{render.resolution_x * render.resolution_percentage // 100}x"
          f"{render.resolution_y * render.resolution_percentage // 100})")


main()
