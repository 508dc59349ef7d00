"""The add-on's data in the .blend: `bpy.types.Scene.dance_evolution` (DanceEvolutionSettings).

Registered automatically by the add-on's registry (see dance_evolution/__init__.py), even when the
compiled core is missing, so that a file's population stays readable and is never dropped.
"""
