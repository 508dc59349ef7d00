"""The Breed panel (the breeding tool, mutation power, the generation) and the Dancers panel
(per dancer: Mutate, Cross Over, Save, Load). Both are greyed until there is a population."""

import bpy

from .common import (DANCER_ICONS, DanceTabPanel, breed_tool_running, operator_button, population, settings,
                     wrapped_labels)

DANCER_COUNT = len(DANCER_ICONS)


class DANCEVO_PT_breeding(DanceTabPanel, bpy.types.Panel):
    bl_idname = "DANCEVO_PT_breeding"
    bl_label = "Breed"
    bl_order = 2

    def draw(self, context):
        layout = self.layout
        props = settings(context)
        current = population(context)
        layout.enabled = current is not None
        if current is None:
            wrapped_labels(layout, context, "Make a new population first.", icon='INFO')

        running = breed_tool_running()
        row = layout.row()
        row.scale_y = 1.6
        row.operator("dancevo.breed_tool", text="Breeding… Esc stops" if running else "Breed in Viewport",
                     icon='RESTRICT_SELECT_OFF', depress=running)  # ours: always registered with the panels
        layout.prop(props, "mutation_power", slider=True)
        layout.prop(props, "plain_mutants")

        column = layout.column(align=True)
        label = column.row()
        label.alignment = 'CENTER'
        label.label(text=generation_text(current))
        row = column.row(align=True)
        operator_button(row, "dancevo.generation_back", "Back", 'TRIA_LEFT')
        operator_button(row, "dancevo.generation_forward", "Forward", 'TRIA_RIGHT')


class DANCEVO_PT_dancers(DanceTabPanel, bpy.types.Panel):
    bl_idname = "DANCEVO_PT_dancers"
    bl_label = "Dancers"
    bl_order = 3

    def draw(self, context):
        layout = self.layout
        layout.enabled = population(context) is not None
        column = layout.column(align=True)
        for number in range(1, DANCER_COUNT + 1):
            row = column.row(align=True)
            name = row.row(align=True)
            name.ui_units_x = 1.7  # the colour of its clothes and its number, as on stage
            name.label(text=str(number), icon=DANCER_ICONS[number - 1])
            operator_button(row, "dancevo.mutate", "Mutate", dancer=number)  # power: the slider
            operator_button(row, "dancevo.crossover", "Cross", dancer=number)
            files = row.row(align=True)
            files.ui_units_x = 2.4
            operator_button(files, "dancevo.save_dancer", "", 'EXPORT', dancer=number)
            operator_button(files, "dancevo.load_dancer", "", 'IMPORT', dancer=number)


def generation_text(current):
    """Generations count from 1 here (the core counts from 0)."""
    if current is None:
        return "No generation yet"
    return (f"Generation {current.generation + 1} of {current.generation_count} · "
            f"{current.motion.capitalize()} motion")
