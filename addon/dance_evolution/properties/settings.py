"""DanceEvolutionSettings: the song, the breeding options, the hearing options, and the population.

`bpy.types.Scene.dance_evolution` holds one per scene. The population itself (every generation, lineage,
innovation history, generator state, the song's path) is the core's JSON text in `population_json`, a
hidden string property: measured, a multi-megabyte string in a property is saved,
reopened and undone exactly and costs well under a millisecond to read or write, where a Text datablock
costs tens of milliseconds per write. `population_token` changes with every write, so that the in-memory
cache (state/) knows when undo, a reopened file or another scene hands it a different population.
"""

import bpy
from bpy.props import BoolProperty, EnumProperty, FloatProperty, IntProperty, PointerProperty, StringProperty

from ..pure import body_parts

# The "musical" preset's values (cpp/audio/hearing_params.cpp): what the custom fields start from.
MUSICAL = {"bands": 'LOG', "alpha": 1.0, "beta": 3.0, "gamma": 0.5}
PAPER = {"bands": 'PAPER', "alpha": 1.0, "beta": 6.0, "gamma": 0.8}
PRESETS = {'MUSICAL': MUSICAL, 'PAPER': PAPER}

# The core's motion models (cpp/motion/motion_model.hpp), as the panel and the operator offer them.
MOTION_MODELS = [
    ('MUSICAL', "Musical", "Moves timed by the song: still in silence, bigger and faster when it is "
                           "loud, hitting the beat; feet on the floor"),
    ('PAPER', "Paper", "The 2010 paper's motor model exactly: each output sets a joint's speed, whatever "
                       "the song does"),
]


def _copy_preset(settings, _context):
    """When custom hearing is switched on, start from the chosen preset's values."""
    if settings.use_custom_hearing:
        values = PRESETS.get(settings.hearing_preset, MUSICAL)
        settings.bands = values["bands"]
        settings.alpha, settings.beta, settings.gamma = values["alpha"], values["beta"], values["gamma"]


class DanceEvolutionSettings(bpy.types.PropertyGroup):
    """Dance Evolution's settings and population for one scene."""

    song_path: StringProperty(
        name="Song",
        description="The song the dancers hear: an audio file (WAV, FLAC, OGG, MP3) or a MIDI file",
        subtype='FILE_PATH',
    )
    midi_sound_path: StringProperty(
        name="Sound",
        description="For a MIDI song: an audio file of the same song, for the sound strip (the dancers "
                    "still hear the MIDI); empty: FluidSynth renders the MIDI",
        subtype='FILE_PATH',
    )
    seed: IntProperty(
        name="Seed",
        description="Seed of a new random population: the same seed and the same picks give the same "
                    "dancers on any machine",
        default=1, min=0,
    )
    mutation_power: FloatProperty(
        name="Mutation Power",
        description="How far the mutants of a picked dancer move from it: 0 a little, 1 a lot",
        default=0.5, min=0.0, max=1.0, subtype='FACTOR',  # FACTOR: drawn as a slider
    )
    plain_mutants: BoolProperty(
        name="Plain Mutants",
        description="Mutate shows four random mutants instead of the four most different of 24 candidates "
                    "(each danced on the song's clips: the variants worth looking at)",
        default=False,
    )
    breed_parts: EnumProperty(
        name="Parts",
        description="The body parts a Mutate changes (the others dance exactly as the kept dancer's) and a "
                    "Graft gives the other dancers; every part: a mutation of the whole body",
        items=body_parts.enum_items(),
        options={'ENUM_FLAG'},
        default=set(body_parts.PART_IDS),
    )
    motion_model: EnumProperty(
        name="Motion",
        description="How a new population's dancers move (a population keeps its model; a saved dancer "
                    "keeps it on another song)",
        items=MOTION_MODELS,
        default='MUSICAL',
    )
    hearing_preset: EnumProperty(
        name="Hearing",
        description="How a new population hears audio songs",
        items=[
            ('MUSICAL', "Musical", "Log-spaced bands, Hann window, log spectral flux: clear beats in "
                                   "most music"),
            ('PAPER', "Paper", "The 2010 paper's hearing: its bands, rectangular window, energy ratio"),
        ],
        default='MUSICAL',
    )
    use_custom_hearing: BoolProperty(
        name="Custom Hearing",
        description="Use the band layout and a, b, g below instead of the preset's (for a new "
                    "population)",
        default=False, update=_copy_preset,
    )
    bands: EnumProperty(
        name="Bands",
        description="How the spectrum is split into the 16 bands the dancers hear",
        items=[
            ('PAPER', "Paper", "The paper's band layout"),
            ('LOG', "Logarithmic", "Bands of equal width in octaves"),
        ],
        default='LOG',
    )
    alpha: FloatProperty(
        name="a",
        description="Steepness of the pulse's sigmoid f(x) = 1 / (1 + exp(-a (x - b)))",
        default=MUSICAL["alpha"], min=0.001, max=100.0, soft_max=10.0,
    )
    beta: FloatProperty(
        name="b",
        description="The novelty at which a band's pulse is one half",
        default=MUSICAL["beta"], min=-100.0, max=100.0, soft_min=-20.0, soft_max=20.0,
    )
    gamma: FloatProperty(
        name="g",
        description="Decay of a pulse per step (1/43 s): 0 no memory, near 1 long fades",
        default=MUSICAL["gamma"], min=0.0, max=0.999, subtype='FACTOR',
    )
    generation: IntProperty(
        name="Generation",
        description="The generation the dancers perform (0 is the first)",
        default=0, min=0,
    )
    generation_count: IntProperty(
        name="Generations",
        description="How many generations the population holds (going back and breeding again "
                    "branches, nothing is lost)",
        default=0, min=0,
    )
    generation_trail: IntProperty(
        name="Trail",
        description="The generation Forward leads towards: the one you came back from, jumped to or bred "
                    "last (-1: none; pure/lineage.py)",
        default=-1, min=-1,
        options={'HIDDEN'},
    )
    song_description: StringProperty(
        name="Song Info",
        description="What the core read from the song file",
    )
    population_json: StringProperty(
        name="Population",
        description="The whole population as the core's JSON text (kept in the .blend)",
        options={'HIDDEN'},
    )
    population_token: StringProperty(
        name="Population Token",
        description="Changes with every write of the population, so that cached copies know when "
                    "they are out of date",
        options={'HIDDEN'},
    )


def register():
    bpy.types.Scene.dance_evolution = PointerProperty(
        type=DanceEvolutionSettings, name="Dance Evolution",
        description="Dance Evolution's song, options and population")


def unregister():
    del bpy.types.Scene.dance_evolution
