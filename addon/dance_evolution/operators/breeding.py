"""Breeding, as in the paper: pick a dancer to mutate or cross over; walk back and forward."""

import bpy
from bpy.props import BoolProperty, FloatProperty

from .. import state
from . import common


class DANCEVO_OT_mutate(common.NeedsPopulation, bpy.types.Operator):
    """Keep this dancer and replace the other four with its mutants"""
    bl_idname = "dancevo.mutate"
    bl_label = "Mutate"
    bl_options = {'REGISTER', 'UNDO'}

    dancer: common.dancer_property("The dancer to keep and mutate (1 to 5)")
    power: FloatProperty(name="Power", description="How far the mutants move from it (0 to 1); not set: "
                                                    "the Mutation Power slider",
                         default=0.5, min=0.0, max=1.0, subtype='FACTOR', options={'SKIP_SAVE'})
    plain: BoolProperty(name="Plain Mutants", description="Four random mutants, not the four most different "
                                                          "of 24; not set: the Plain Mutants checkbox",
                        default=False, options={'SKIP_SAVE'})

    def _execute(self, context):
        # The power used is written back, so that the redo panel shows it and a redo breeds with it
        # (SKIP_SAVE: the next click takes the slider again, not this call's value).
        power = common.resolved(self, "power", common.settings(context).mutation_power)
        # Blender keeps float properties as float32 (0.3 becomes 0.30000001192...); six decimals give
        # back the value typed or scripted, so mutate(power=0.3) breeds what the core's mutate(k, 0.3) does.
        power = round(power, 6)
        plain = common.resolved(self, "plain", common.settings(context).plain_mutants)
        slot = self.dancer - 1
        scene = context.scene

        def mutate(population):
            # On the song, the core shows the four of 24 candidates that differ most (variants.hpp).
            song = None if plain else state.heard_song(scene, population)
            population.mutate(slot, power, song=song)

        state.breed(scene, mutate)
        shown = "four plain mutants" if plain else "the four most different of 24 mutants"
        self.report({'INFO'}, f"Generation {common.settings(context).generation + 1}: dancer {self.dancer} "
                              f"kept, {shown} (power {power:.2f})")
        return {'FINISHED'}


class DANCEVO_OT_crossover(common.NeedsPopulation, bpy.types.Operator):
    """Keep this dancer; each other dancer becomes a child of it and itself"""
    bl_idname = "dancevo.crossover"
    bl_label = "Cross Over"
    bl_options = {'REGISTER', 'UNDO'}

    dancer: common.dancer_property("The dancer to keep and cross with the others (1 to 5)")

    def _execute(self, context):
        slot = self.dancer - 1
        state.breed(context.scene, lambda population: population.crossover(slot))
        self.report({'INFO'}, f"Generation {common.settings(context).generation + 1}: dancer {self.dancer} "
                              "crossed with the others")
        return {'FINISHED'}


def _walk(operator, context, forward):
    population = state.require(context.scene)
    target = population.child_generation if forward else population.parent_generation
    if target is None:
        operator.report({'WARNING'}, "No generation was bred from this one yet" if forward
                        else "This is the first generation")
        return {'CANCELLED'}
    state.breed(context.scene, lambda p: p.go_to(target))
    operator.report({'INFO'}, f"Generation {common.settings(context).generation + 1}")
    return {'FINISHED'}


class _GenerationWalk(common.NeedsPopulation):
    """Back and Forward share everything but their direction."""
    forward = False
    blocked = ""
    bl_options = {'REGISTER', 'UNDO'}

    @classmethod
    def poll(cls, context):
        if not super().poll(context):
            return False
        population = common.population_of(context)
        if (population.child_generation if cls.forward else population.parent_generation) is None:
            cls.poll_message_set(cls.blocked)
            return False
        return True

    def _execute(self, context):
        return _walk(self, context, forward=self.forward)


class DANCEVO_OT_generation_back(_GenerationWalk, bpy.types.Operator):
    """Go back to the generation these dancers were bred from (breeding again there starts a branch)"""
    bl_idname = "dancevo.generation_back"
    bl_label = "Previous Generation"
    forward = False
    blocked = "This is the first generation"


class DANCEVO_OT_generation_forward(_GenerationWalk, bpy.types.Operator):
    """Go forward to the newest generation bred from this one"""
    bl_idname = "dancevo.generation_forward"
    bl_label = "Next Generation"
    forward = True
    blocked = "No generation was bred from this one yet"
