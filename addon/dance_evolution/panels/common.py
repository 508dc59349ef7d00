"""What every panel of the Dance tab shares: where it lives, and read-only looks at the add-on's state."""

import textwrap

from .. import state
from ..operators import breed_tool

TAB = "Dance"

# Bone colour-set icons closest to the dancers' clothes (rigs/dancer.py): red, amber, green, blue, purple.
DANCER_ICONS = ('COLORSET_01_VEC', 'COLORSET_02_VEC', 'COLORSET_03_VEC', 'COLORSET_04_VEC',
                'COLORSET_06_VEC')


class DanceTabPanel:
    """Mixin: a panel in the 3D View sidebar's Dance tab, drawn only when the add-on's settings exist
    (if the compiled core is missing, the add-on shows its own explanation panel instead)."""
    bl_space_type = 'VIEW_3D'
    bl_region_type = 'UI'
    bl_category = TAB

    @classmethod
    def poll(cls, context):
        return settings(context) is not None


def settings(context):
    """The scene's Dance Evolution settings (a PropertyGroup), or None before registration."""
    scene = context.scene
    return getattr(scene, "dance_evolution", None) if scene is not None else None


def population(context):
    """The scene's live population, or None (none made yet, or a stored one that does not parse)."""
    return state.current(context.scene)


def breed_tool_running():
    return breed_tool.is_running()


def wrapped_labels(layout, context, text, icon='NONE'):
    """Draw `text` as labels that fit the sidebar's width (Blender does not wrap labels itself).
    The first line carries `icon`; the others are indented to match."""
    ui_scale = context.preferences.system.ui_scale or 1.0  # 0 without a window (a headless test reading a panel)
    region = context.region
    width = region.width if region is not None else 240
    chars = max(16, int((width - 50 * ui_scale) / (7.5 * ui_scale)))
    lines = [line for paragraph in text.splitlines() for line in (textwrap.wrap(paragraph, chars) or [""])]
    column = layout.column(align=True)
    column.scale_y = 0.8
    for number, line in enumerate(lines or [""]):
        line_icon = icon if number == 0 else ('BLANK1' if icon != 'NONE' else 'NONE')
        column.label(text=line, icon=line_icon)


def property_form(layout):
    """Blender's settings look: labels on the left, fields on the right, no animate dots (these are
    the add-on's settings, not keyable scene values). Returns `layout`."""
    layout.use_property_split = True
    layout.use_property_decorate = False
    return layout


def operator_button(layout, idname, text, icon='NONE', **properties):
    """A button for operator `idname` with its tooltip from the operator's description, and
    `properties` set on it. Unset properties keep the operator's own default (the scene's settings)."""
    button = layout.operator(idname, text=text, icon=icon)
    if button is None:  # an operator that is not registered: Blender has drawn its error button
        return None
    for name, value in properties.items():
        setattr(button, name, value)
    return button
