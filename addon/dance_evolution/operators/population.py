"""New populations: random from a seed, or from saved dancer files.

Both hear and parse everything first and change the scene only after, so a bad song or dancer file
leaves the scene exactly as it was. From the panel both run as jobs (operators/jobs.py): the status bar
says what is heard, then made, and Esc before the dancers are made leaves the scene as it was.
"""

import os

import bpy
from bpy.props import CollectionProperty, EnumProperty, IntProperty, StringProperty

from .. import core, state
from .. import scene as dance_scene
from ..properties.settings import MOTION_MODELS
from ..state import songs
from . import common, jobs

SONG_GLOB = "*.wav;*.flac;*.ogg;*.oga;*.mp3;*.mid;*.midi;*.kar"


def _hear(context, path, hearing, share=0.6):
    """The song heard, the cursor counting the first `share` of the job (its progress is begun)."""
    wm = context.window_manager
    return songs.listen(path, hearing, progress=lambda done: wm.progress_update(int(1000 * share * done)))


def _midi_sound(options, song_path, song):
    """Steps: for a MIDI song, its sound strip's audio (rendered by FluidSynth the first time, a step
    the window stays alive in); None for an audio song."""
    if song.kind != "midi":
        return None
    return (yield from dance_scene.midi_sound_steps(songs.absolute(song_path), song.seconds,
                                                    options.midi_sound_path))


def kept_note(kept):
    """What the report adds when the replaced population was kept (issue 14, item 2)."""
    return f"; the previous one is kept as '{kept}' (New Population > Kept Populations)" if kept else ""


class DANCEVO_OT_new_population(jobs.Job, bpy.types.Operator):
    """Hear the song and start five random dancers on it (the population they replace, if bred, is kept:
    New Population > Kept Populations)"""
    bl_idname = "dancevo.new_population"
    bl_label = "New Population"
    bl_options = {'REGISTER', 'UNDO'}

    song: StringProperty(name="Song", description="The song to dance to: audio (WAV, FLAC, OGG, MP3) or "
                                                   "MIDI; empty: the scene's song", subtype='FILE_PATH')
    seed: IntProperty(name="Seed", description="Seed of the random population; not set: the scene's seed",
                      default=1, min=0, options={'SKIP_SAVE'})
    motion: EnumProperty(name="Motion", description="How the dancers move; not set: the scene's choice",
                         items=MOTION_MODELS, default='MUSICAL', options={'SKIP_SAVE'})
    filepath: StringProperty(subtype='FILE_PATH', options={'HIDDEN', 'SKIP_SAVE'})
    filter_glob: StringProperty(default=SONG_GLOB, options={'HIDDEN'})

    job_title = "New population"

    def invoke(self, context, _event):
        self.interactive = True  # a job: the status bar says what is heard, then made
        if not self.properties.is_property_set("song") and not common.settings(context).song_path:
            context.window_manager.fileselect_add(self)
            return {'RUNNING_MODAL'}
        return self.execute(context)

    def steps(self, context):
        scene = context.scene
        options = common.settings(context)
        song_path = self.song or self.filepath or options.song_path
        seed = common.resolved(self, "seed", options.seed)
        motion = common.resolved(self, "motion", options.motion_model)
        hearing = state.hearing_from_settings(options)
        yield 0.0, f"hearing {os.path.basename(song_path)}"
        song = _hear(context, song_path, hearing)
        sound = yield from _midi_sound(options, song_path, song)
        yield 0.6, "making the five dancers"
        population = core.require().Population.new_random(seed, kind=song.kind, hearing=hearing,
                                                          motion=motion.lower())
        kept = state.start(scene, population, song, song_path, sound=sound)
        options.seed = seed
        options.motion_model = motion
        return (f"New population (seed {seed}, {motion.lower()} motion) dancing to "
                f"{os.path.basename(song_path)} ({song.kind}, {song.seconds:.1f} s)" + kept_note(kept))


class DANCEVO_OT_new_population_from_dancers(jobs.Job, bpy.types.Operator):
    """Start a population from saved dancer files (1 to 5); mutants of them fill the free places"""
    bl_idname = "dancevo.new_population_from_dancers"
    bl_label = "New Population from Dancers"
    bl_options = {'REGISTER', 'UNDO'}

    directory: StringProperty(name="Folder", description="Folder of the chosen dancer files",
                              subtype='DIR_PATH')
    files: CollectionProperty(name="Files", description="Dancer files in the folder",
                              type=bpy.types.OperatorFileListElement)
    filepaths: CollectionProperty(name="File Paths", description="Dancer files by full path (for scripts)",
                                  type=bpy.types.OperatorFileListElement)
    seed: IntProperty(name="Seed", description="Seed for the mutants; not set: the scene's seed",
                      default=1, min=0, options={'SKIP_SAVE'})
    song: StringProperty(name="Song", description="The song to dance to; empty: the scene's song",
                         subtype='FILE_PATH')
    filter_glob: StringProperty(default=common.DANCE_FILE_GLOB, options={'HIDDEN'})

    job_title = "New population from dancers"

    def invoke(self, context, _event):
        self.interactive = True
        folder = common.dancer_folder(context)
        if folder and not self.directory:
            self.directory = folder
        context.window_manager.fileselect_add(self)
        return {'RUNNING_MODAL'}

    def _paths(self):
        paths = [item.name for item in self.filepaths if item.name]
        paths += [os.path.join(self.directory, item.name) for item in self.files if item.name]
        return paths

    def steps(self, context):
        _core = core.require()
        options = common.settings(context)
        paths = self._paths()
        if not 1 <= len(paths) <= 5:
            raise ValueError(f"choose 1 to 5 dancer files, not {len(paths)}")
        read = [common.read_text(path) for path in paths]
        seed = common.resolved(self, "seed", options.seed)
        population = _core.Population.from_dancers(seed, [text for _, text in read],
                                                   [name for name, _ in read])
        song_path = self.song or options.song_path
        yield 0.0, f"hearing {os.path.basename(song_path)}"
        song = _hear(context, song_path, population.hearing)
        # The core's one fits-check: the first dancer's file is named, and the song.
        _core.check_dancer(read[0][1], read[0][0], song_kind=song.kind, song_name=songs.absolute(song_path))
        sound = yield from _midi_sound(options, song_path, song)
        yield 0.6, "making the five dancers"
        kept = state.start(context.scene, population, song, song_path, sound=sound)
        options.seed = seed
        common.remember_dancer_folder(context, read[0][0])
        if population.kind == "audio":
            state.show_hearing(options, population.hearing)
        options.motion_model = population.motion.upper()  # the founders' model
        return f"New population from {len(paths)} dancer file(s)" + kept_note(kept)
