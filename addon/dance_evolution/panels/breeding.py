"""The Breed panel (the breeding tool, mutation power, the body parts a breed changes, the generation with
Back, Forward and Go to), its Lineage sub-panel (how this generation was bred, the kept dancer, where each
dancer came from, the tree of branches) and the Dancers panel (Mutate, Cross Over, Graft, Save, Load:
a row each, a button per dancer). All are greyed until there is a population."""

import bpy

from .. import state
from ..operators.breeding import draw_parts
from ..pure import body_parts
from ..pure import lineage as pure_lineage
from .common import (DANCER_ICONS, DanceTabPanel, breed_tool_running, operator_button, population, settings,
                     wrapped_labels)

DANCER_COUNT = len(DANCER_ICONS)
BRANCHES_SHOWN = 12   # more would push the rest of the tab away; Go to Generation lists every generation
INDENT_LIMIT = 4      # branches deeper than this are drawn at this depth (the label says where they fork)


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
        draw_parts(layout, props)
        why = body_parts.why_not_mutate(props.breed_parts)
        if why:
            layout.label(text=why, icon='ERROR')

        column = layout.column(align=True)
        label = column.row()
        label.alignment = 'CENTER'
        label.label(text=generation_text(current))
        row = column.row(align=True)
        operator_button(row, "dancevo.generation_back", "Back", 'TRIA_LEFT')
        operator_button(row, "dancevo.generation_forward", "Forward", 'TRIA_RIGHT')
        operator_button(column, "dancevo.go_to_generation", "Go to Generation…", 'VIEWZOOM')


class DANCEVO_PT_lineage(DanceTabPanel, bpy.types.Panel):
    bl_idname = "DANCEVO_PT_lineage"
    bl_parent_id = "DANCEVO_PT_breeding"
    bl_label = "Lineage"

    def draw(self, context):
        layout = self.layout
        found = state.lineage.of(context.scene) if population(context) is not None else None
        if found is None:
            layout.enabled = False
            layout.label(text="No generation yet")
            return
        generation = found[found.current]
        wrapped_labels(layout, context, f"Generation {found.current + 1}: "
                                        f"{state.lineage.how(found, found.current)}")
        kept = generation.kept
        layout.label(text=f"Kept: dancer {kept + 1}" if kept is not None else "Kept: none", icon='PINNED')
        column = layout.column(align=True)
        for slot, words in enumerate(state.lineage.origins(found)):
            column.label(text=f"{slot + 1}  {words}", icon=DANCER_ICONS[slot])
        draw_branches(layout, found)


def draw_branches(layout, found):
    """The tree of branches: a button per branch going to its newest generation, indented under the
    branch it forks from, the current one pressed."""
    layout.label(text="Branches")
    here = found.branch_of(found.current)
    column = layout.column(align=True)
    branches = found.tree_order()
    for branch in branches[:BRANCHES_SHOWN]:
        row = column.row(align=True)
        for _level in range(min(branch.depth, INDENT_LIMIT)):
            row.label(text="", icon='BLANK1')
        button = row.operator("dancevo.go_to_generation", text=pure_lineage.branch_label(branch),
                              icon='RADIOBUT_ON' if branch is here else 'RADIOBUT_OFF', depress=branch is here)
        if button is not None:
            button.generation = branch.tip + 1
    if len(branches) > BRANCHES_SHOWN:
        layout.label(text=f"… {len(branches) - BRANCHES_SHOWN} more: Go to Generation lists them all")


# A row per action, a button per dancer (its number, under its colour): five actions fit the sidebar's
# width, where five buttons in each dancer's row did not.
class DANCEVO_PT_dancers(DanceTabPanel, bpy.types.Panel):
    bl_idname = "DANCEVO_PT_dancers"
    bl_label = "Dancers"
    bl_order = 3

    def draw(self, context):
        layout = self.layout
        props = settings(context)
        layout.enabled = population(context) is not None
        graft_why = body_parts.why_not_graft(props.breed_parts)
        # (label, operator, why it is greyed or ''); Mutate and Graft take the Breed panel's power and parts.
        actions = (("Mutate", "dancevo.mutate", body_parts.why_not_mutate(props.breed_parts)),
                   ("Cross", "dancevo.crossover", ""), ("Graft", "dancevo.graft", graft_why),
                   ("Save", "dancevo.save_dancer", ""), ("Load", "dancevo.load_dancer", ""))
        column = layout.column(align=True)
        row = column.row(align=True)
        _action_label(row, "")
        for number in range(1, DANCER_COUNT + 1):
            row.label(text=str(number), icon=DANCER_ICONS[number - 1])  # the colour of its clothes, as on stage
        for label, idname, why in actions:
            row = column.row(align=True)
            _action_label(row, label)
            buttons = row.row(align=True)
            buttons.enabled = not why
            for number in range(1, DANCER_COUNT + 1):
                operator_button(buttons, idname, str(number), dancer=number)
        if graft_why:
            wrapped_labels(layout, context, f"Graft: {graft_why[0].lower()}{graft_why[1:]}.", icon='INFO')


def _action_label(row, text):
    cell = row.row()
    cell.ui_units_x = 2.8
    cell.label(text=text)


def generation_text(current):
    """Generations count from 1 here (the core counts from 0)."""
    if current is None:
        return "No generation yet"
    return (f"Generation {current.generation + 1} of {current.generation_count} · "
            f"{current.motion.capitalize()} motion")
