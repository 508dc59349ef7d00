"""The scene around the dancers: collection, camera, light, floor, render settings, and the song.

Public API:
- setup_scene(scene, channel_map, floor=True) -> {"collection", "dancers", "bodies", "camera", "light", "floor"}
- set_song(scene, path, seconds, fps=None, sound=None, pack=False) -> {"frames", "fps", "strip", "midi"};
  midi_sound_steps(midi_path, seconds, chosen="") -> (audio or None, pack, note): what a MIDI song plays
- song_frame_count(scene, seconds) / frames_for_seconds(seconds, fps): how many frames a song needs
- frame_dancers(scene, camera, dancers); configure_render(scene); configure_view3d(space)
Frame 1 is song time 0 (see song.py).
"""

from .setup import (
    COLLECTION_NAME,
    configure_render,
    configure_view3d,
    ensure_collection,
    frame_dancers,
    setup_scene,
)
from .song import (
    SONG_STRIP_NAME,
    frames_for_seconds,
    is_midi,
    midi_sound_steps,
    our_song_strips,
    scene_fps,
    set_song,
    song_frame_count,
)

__all__ = [
    "COLLECTION_NAME", "SONG_STRIP_NAME", "configure_render", "configure_view3d", "ensure_collection",
    "frame_dancers", "frames_for_seconds", "is_midi", "midi_sound_steps", "our_song_strips", "scene_fps", "set_song",
    "setup_scene", "song_frame_count",
]
