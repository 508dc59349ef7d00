"""The demo inside Blender: the add-on enabled, the sample song loaded, five dancers dancing.

    blender --factory-startup --python tools/demo_scene.py                       # a window: plays
    blender -b --factory-startup --python tools/demo_scene.py -- --preview DIR   # no display: renders

With a window it opens the 3D View through the camera with the sidebar shown and starts playback
(music and dance in sync). In background mode it renders a short preview instead, with the add-on's
own pictures (dance_evolution.pictures): SECONDS (default 4) of Workbench frames at 640x360 into
DIR/preview.mp4 with the song's audio; if the video cannot be written it makes DIR/contact_sheet.png
(the five dancers at a few moments) instead. It prints the paths it wrote.

The add-on is found where tools/install-addon.sh installed it (Blender's user scripts), else in
DANCEVO_ADDON_DIR (default build/addon, the packaged build).
Options after "--": --song FILE, --seed N, --preview DIR, --seconds S.
"""

import argparse
import os
import sys

import addon_utils
import bpy

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
DEFAULT_SONG = os.path.join(ROOT, "samples", "demo_dnb.wav")


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    parser = argparse.ArgumentParser(prog="demo_scene.py")
    parser.add_argument("--song", default=DEFAULT_SONG)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--preview", metavar="DIR", help="render a preview into DIR (no window)")
    parser.add_argument("--seconds", type=float, default=4.0)
    return parser.parse_args(argv)


def fail(message):
    print(f"demo: {message}", file=sys.stderr)
    sys.stderr.flush()
    os._exit(1)  # from a --python script or a timer, the only way to give the shell a failing status


def enable_addon():
    fallback = os.environ.get("DANCEVO_ADDON_DIR", os.path.join(ROOT, "build", "addon"))
    installed = any(m.__name__ == "dance_evolution" for m in addon_utils.modules(refresh=True))
    if not installed and fallback not in sys.path:
        sys.path.insert(0, fallback)
    if addon_utils.enable("dance_evolution", default_set=True) is None:
        fail(f"cannot enable the add-on dance_evolution (run tools/install-addon.sh, or build {fallback})")


def clear_factory_objects():
    for name in ("Cube", "Light", "Camera"):
        obj = bpy.data.objects.get(name)
        if obj is not None:
            bpy.data.objects.remove(obj)


def make_population(args, override=None):
    scene = bpy.context.scene
    settings = scene.dance_evolution
    settings.song_path = args.song
    settings.seed = args.seed
    try:
        if override:
            with bpy.context.temp_override(**override):
                bpy.ops.dancevo.new_population(song=args.song, seed=args.seed)
        else:
            bpy.ops.dancevo.new_population(song=args.song, seed=args.seed)
    except RuntimeError as error:
        fail(f"no population for {args.song}: {error}")
    return scene


# -- with a window ------------------------------------------------------------------------------

def show_and_play(args):
    window = bpy.context.window_manager.windows[0]
    areas = [a for a in window.screen.areas if a.type == 'VIEW_3D']
    area = max(areas, key=lambda a: a.width * a.height)
    region = next(r for r in area.regions if r.type == 'WINDOW')
    override = {"window": window, "area": area, "region": region}
    scene = make_population(args, override)
    from dance_evolution import scene as dance_scene
    space = area.spaces.active
    dance_scene.configure_view3d(space)
    space.show_region_ui = True
    space.overlay.show_floor = False
    space.overlay.show_axis_x = space.overlay.show_axis_y = False
    space.overlay.show_cursor = False
    scene.frame_set(scene.frame_start)
    with bpy.context.temp_override(**override):
        bpy.ops.view3d.view_center_camera()
        bpy.ops.screen.animation_play()
    window.workspace.status_text_set(
        "Dance Evolution: five dancers hear the song. Click the Dance tab at the sidebar's right edge, "
        "then Breed in Viewport: click the dancer you like to mutate it, right-click to cross it over.")
    print(f"demo: {scene.frame_end} frames of {os.path.basename(args.song)} playing (Space pauses)")


# -- without a display --------------------------------------------------------------------------

def render_preview(args):
    """The add-on's own pictures (dance_evolution.pictures): the preview MP4, else a contact sheet."""
    from dance_evolution import pictures, state
    clear_factory_objects()
    scene = make_population(args)
    out = os.path.abspath(args.preview)
    os.makedirs(out, exist_ok=True)
    seconds = min(args.seconds, state.heard_song(scene).seconds)  # a preview inside the song
    try:
        video, per_frame = pictures.preview_mp4(scene, os.path.join(out, "preview.mp4"), 0.0, seconds)
        print(f"demo: the preview ({seconds:g} s with the song, {per_frame:.2f} s a frame): {video}")
    except ValueError as error:  # e.g. a Blender without FFmpeg
        print(f"demo: no video ({error}); making a contact sheet instead", file=sys.stderr)
        sheet, per_cell = pictures.contact_sheet_timed(scene, os.path.join(out, "contact_sheet.png"))
        print(f"demo: the contact sheet ({per_cell:.2f} s a render): {sheet}")


def main():
    args = parse_args()
    args.song = os.path.abspath(args.song)
    enable_addon()
    if bpy.app.background:
        render_preview(args)
        return
    # Factory preferences (--factory-startup), never saved: no splash over the dancers, and a sidebar
    # beside the viewport rather than over the fifth dancer.
    bpy.context.preferences.view.show_splash = False
    bpy.context.preferences.system.use_region_overlap = False
    clear_factory_objects()

    def when_the_window_is_up():
        show_and_play(args)
        return None

    bpy.app.timers.register(when_the_window_is_up, first_interval=0.5)


main()
