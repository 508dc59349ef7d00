"""DanceEvolutionLibrary: the populations a scene kept, and where its dancer files are.

`bpy.types.Scene.dance_evolution_library`. A new population replaces the scene's current one; the one it
replaces, when it holds bred generations, is kept here (its whole JSON, every generation), so the
animator can return to it (New Population > Kept Populations; issue 14, item 2). Registered even
without the compiled core, so that a file's kept populations are never dropped.
"""

import bpy
from bpy.props import CollectionProperty, IntProperty, PointerProperty, StringProperty


class DanceEvolutionKeptPopulation(bpy.types.PropertyGroup):
    """A population the scene had before a new one replaced it."""

    # `name` (the list's label) is PropertyGroup's own: the song, the generations, when it was kept.
    population_json: StringProperty(name="Population", options={'HIDDEN'},
                                    description="The whole population as the core's JSON text")
    song_path: StringProperty(name="Song", subtype='FILE_PATH', description="The song it danced to")
    song_description: StringProperty(name="Song Info", description="What the core heard in the song")
    generation: IntProperty(name="Generation", description="The generation it showed (0 is the first)",
                            default=0, min=0)
    generation_count: IntProperty(name="Generations", description="How many generations it holds",
                                  default=0, min=0)
    kept_at: StringProperty(name="Kept At", description="When a new population replaced it")


class DanceEvolutionLibrary(bpy.types.PropertyGroup):
    """Kept populations and the folder of dancer files."""

    populations: CollectionProperty(type=DanceEvolutionKeptPopulation, name="Kept Populations")
    index: IntProperty(name="Kept Population", description="The kept population chosen in the list",
                       default=0, min=0)
    dancer_folder: StringProperty(name="Dancer Files", subtype='DIR_PATH',
                                  description="The folder dancer files were last saved to or loaded from "
                                              "(Load Dancer opens there)")


def register():
    bpy.types.Scene.dance_evolution_library = PointerProperty(
        type=DanceEvolutionLibrary, name="Dance Evolution Library",
        description="Dance Evolution's kept populations and dancer folder")


def unregister():
    del bpy.types.Scene.dance_evolution_library
