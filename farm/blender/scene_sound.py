"""What the assembly needs from a shot's .blend, inside Blender (no add-on needed): its frame rate, and
the scene's sound over the rendered frames, mixed down by Blender exactly as the scene plays it (every
sound strip, its offset and volume):

    blender -b --factory-startup SHOT.blend --python-exit-code 1 \
        --python farm/blender/scene_sound.py -- SHOT.blend FIRST LAST INFO.json [SOUND.wav]

INFO.json gets {"fps": F, "fps_base": B, "sound_strips": N}; SOUND.wav (16-bit PCM at the scene's mix
rate) is written only when asked for. Exit codes: 0 done, 3 bad input (the .blend did not open, or a
sound was asked for and the scene has no sound strip), 4 the mixdown failed.
"""

import json
import os
import sys

import bpy

PROGRAM = "dancevo-farm-sound"
BAD_INPUT, WRITE_FAILED = 3, 4


def fail(code, message):
    print(f"{PROGRAM}: error: {message}", file=sys.stderr)
    sys.stderr.flush()
    sys.exit(code)


def sound_strips(scene):
    editor = scene.sequence_editor
    if editor is None:
        return []
    strips = getattr(editor, "strips_all", None)  # Blender 5 renamed sequences_all to strips_all
    strips = editor.sequences_all if strips is None else strips
    return [strip for strip in strips if strip.type == 'SOUND' and not strip.mute]


def main():
    arguments = sys.argv[sys.argv.index("--") + 1:]
    blend, first, last, info = arguments[:4]
    sound = arguments[4] if len(arguments) > 4 else None
    if os.path.abspath(bpy.data.filepath or "") != os.path.abspath(blend):
        fail(BAD_INPUT, f"{blend}: Blender could not open it (see the lines above)")
    scene = bpy.context.scene
    strips = sound_strips(scene)
    with open(info, "w", encoding="utf-8") as handle:
        json.dump({"fps": scene.render.fps, "fps_base": scene.render.fps_base, "sound_strips": len(strips)}, handle)
    if sound is None:
        return
    if not strips:
        fail(BAD_INPUT, f"{blend}: the scene {scene.name!r} has no sound strip to put in the video "
                        "(give the render \"audio\": false for a silent one)")
    scene.frame_start, scene.frame_end = int(first), int(last)
    result = bpy.ops.sound.mixdown(filepath=sound, check_existing=False, relative_path=False, container='WAV',
                                   codec='PCM', format='S16')
    if 'FINISHED' not in result or not os.path.isfile(sound):
        fail(WRITE_FAILED, f"{sound}: Blender's mixdown did not write it ({result})")


main()
