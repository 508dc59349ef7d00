"""Breeding, as in the paper: pick a dancer to mutate or cross over; graft its body parts onto the others;
walk back and forward through the generations, or go to any of them."""

import bpy
from bpy.props import BoolProperty, EnumProperty, FloatProperty, IntProperty

from .. import state
from ..pure import body_parts
from ..pure import lineage as pure_lineage
from . import common


def parts_property(description):
    """The body parts a breed changes (pure/body_parts.py). SKIP_SAVE and unset: the Breed panel's
    Parts, written back when used (common.resolved), as the power is."""
    return EnumProperty(name="Parts", description=description, items=body_parts.enum_items(),
                        options={'ENUM_FLAG', 'SKIP_SAVE'}, default=set(body_parts.PART_IDS))


# The parts selector, as the body is laid out (the dancer's own left first, as its .L bones are). Not the
# shorthand ARMS and LEGS: Blender draws a group pressed when either side is (pure/body_parts.py).
PART_ROWS = (("HEAD", "TORSO"), ("ARM_L", "ARM_R"), ("LEG_L", "LEG_R"))


def draw_parts(layout, data, name="breed_parts"):
    """A parts selector: the Breed panel's (what Mutate changes and Graft gives, there, in the Dancers
    panel and in the viewport's breeding tool), or an operator's in its redo panel."""
    column = layout.column(align=True)
    column.label(text=f"Parts: {body_parts.describe(getattr(data, name))}")
    for names in PART_ROWS:
        row = column.row(align=True)
        for part in names:
            row.prop_enum(data, name, part)


class _BreedsParts:
    """Mutate and Graft: the redo panel (Adjust Last Operation) draws the six parts, not the shorthand."""

    def draw(self, _context):
        layout = self.layout
        for name in ("dancer", "power", "plain"):
            if name in self.properties.bl_rna.properties:
                layout.prop(self, name)
        draw_parts(layout, self, "parts")


def chosen_parts(operator, context):
    """The parts (ids) the operator's parts, else the Breed panel's, choose; ValueError for none. The
    six parts alone are written back (common.resolved): a group read back from Blender would set both
    sides' bits (pure/body_parts.py)."""
    panel = set(body_parts.chosen(common.settings(context).breed_parts))
    parts = body_parts.chosen(common.resolved(operator, "parts", panel))
    body_parts.core_parts(parts)  # refuses an empty choice, by name
    return parts


class DANCEVO_OT_mutate(_BreedsParts, common.NeedsPopulation, bpy.types.Operator):
    """Keep this dancer and replace the other four with its mutants (only the chosen body parts change)"""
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
    parts: parts_property("The body parts the mutants change; every other part dances exactly as this "
                          "dancer's. Not set: the Breed panel's Parts (every part: the whole body)")

    def _execute(self, context):
        # The power used is written back, so that the redo panel shows it and a redo breeds with it
        # (SKIP_SAVE: the next click takes the slider again, not this call's value).
        power = common.resolved(self, "power", common.settings(context).mutation_power)
        # Blender keeps float properties as float32 (0.3 becomes 0.30000001192...); six decimals give
        # back the value typed or scripted, so mutate(power=0.3) breeds what the core's mutate(k, 0.3) does.
        power = round(power, 6)
        parts = chosen_parts(self, context)
        # The whole body as before, bit for bit: no parts given to the core.
        core_parts = None if body_parts.is_whole_body(parts) else body_parts.core_parts(parts)
        plain = common.resolved(self, "plain", common.settings(context).plain_mutants)
        slot = self.dancer - 1
        scene = context.scene

        def mutate(population):
            # On the song, the core shows the four of 24 candidates that differ most (variants.hpp).
            song = None if plain else state.heard_song(scene, population)
            population.mutate(slot, power, core_parts, song=song)

        state.breed(scene, mutate)
        changed = "" if core_parts is None else f" of its {body_parts.describe(parts)}"
        shown = "four plain mutants" if plain else "the four most different of 24 mutants"
        self.report({'INFO'}, f"Generation {common.settings(context).generation + 1}: dancer {self.dancer} "
                              f"kept, {shown}{changed} (power {power:.2f})")
        return {'FINISHED'}


class DANCEVO_OT_graft(_BreedsParts, common.NeedsPopulation, bpy.types.Operator):
    """Every other dancer takes this dancer's chosen body parts and keeps the rest of itself"""
    bl_idname = "dancevo.graft"
    bl_label = "Graft"
    bl_options = {'REGISTER', 'UNDO'}

    dancer: common.dancer_property("The dancer whose parts the others take (1 to 5)")
    parts: parts_property("The body parts the other dancers take from this one (they dance them as it "
                          "does). Not set: the Breed panel's Parts")

    @classmethod
    def description(cls, context, properties):
        why = body_parts.why_not_graft(common.settings(context).breed_parts)
        return cls.__doc__ + (f". {why}" if why and not properties.is_property_set("parts") else "")

    def _execute(self, context):
        parts = chosen_parts(self, context)
        core_parts = body_parts.core_parts(parts)
        slot = self.dancer - 1
        state.breed(context.scene, lambda population: population.graft(slot, core_parts))
        self.report({'INFO'}, f"Generation {common.settings(context).generation + 1}: the other four took "
                              f"dancer {self.dancer}'s {body_parts.describe(parts)}")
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
    if forward:  # along the way you came back, else to the newest child (pure/lineage.py)
        found = state.lineage.of(context.scene)
        trail = common.settings(context).generation_trail
        target = found.forward_target(trail) if found is not None else population.child_generation
    else:
        target = population.parent_generation
    if target is None:
        operator.report({'WARNING'}, "No generation was bred from this one yet" if forward
                        else "This is the first generation")
        return {'CANCELLED'}
    state.walk(context.scene, target)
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
    """Go forward: back along the way you came, else to the newest generation bred from this one"""
    bl_idname = "dancevo.generation_forward"
    bl_label = "Next Generation"
    forward = True
    blocked = "No generation was bred from this one yet"


_generation_items = []  # Blender keeps no copy of a dynamic enum's strings: they must outlive the menu


def _generation_menu(_operator, context):
    """Every generation, for the search menu: "Generation 7: mutate dancer 3 (power 0.50)"."""
    found = state.lineage.of(context.scene) if context is not None else None
    _generation_items.clear()
    if found is not None:
        for index in reversed(range(len(found))):  # the newest first, the current one marked
            _generation_items.append((str(index), f"Generation {index + 1}: {state.lineage.how(found, index)}",
                                      pure_lineage.generation_description(found, index),
                                      'RIGHTARROW' if index == found.current else 'BLANK1', index))
    return _generation_items or [("NONE", "No generations", "", 'NONE', 0)]


class DANCEVO_OT_go_to_generation(common.NeedsPopulation, bpy.types.Operator):
    """Go to any generation of any branch (breeding there starts a new branch; nothing is lost)"""
    bl_idname = "dancevo.go_to_generation"
    bl_label = "Go to Generation"
    bl_options = {'REGISTER', 'UNDO'}
    bl_property = "choice"  # what the search menu lists

    # SKIP_SAVE: a remembered value would count as set, and the next Go to Generation… would jump there
    # instead of opening the menu.
    generation: IntProperty(name="Generation", description="The generation to go to (1 is the first)",
                            default=1, min=1, options={'SKIP_SAVE'})
    choice: EnumProperty(name="Generation", description="The generation to go to, from the list",
                         items=_generation_menu, options={'HIDDEN', 'SKIP_SAVE'})

    @classmethod
    def description(cls, context, properties):
        """A branch's button says where it goes."""
        found = state.lineage.of(context.scene) if properties.is_property_set("generation") else None
        if found is None or not 1 <= properties.generation <= len(found):
            return cls.__doc__
        index = properties.generation - 1
        return (f"Go to generation {properties.generation}: {state.lineage.how(found, index)} "
                f"({pure_lineage.generation_description(found, index)})")

    def invoke(self, context, _event):
        if self.properties.is_property_set("generation"):
            return self.execute(context)
        context.window_manager.invoke_search_popup(self)  # then execute() with the choice
        return {'RUNNING_MODAL'}

    def _execute(self, context):
        if self.properties.is_property_set("choice") and self.choice != "NONE":
            self.generation = int(self.choice) + 1
        population = state.require(context.scene)
        if not 1 <= self.generation <= population.generation_count:
            raise ValueError(f"there is no generation {self.generation}: the population has "
                             f"{population.generation_count}")
        state.walk(context.scene, self.generation - 1)
        self.report({'INFO'}, f"Generation {self.generation} of {population.generation_count}")
        return {'FINISHED'}
