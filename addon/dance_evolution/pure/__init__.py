"""The add-on's pure Python: logic that needs no Blender, kept apart from bpy as glTF-Blender-IO keeps
io/ beside blender/, so that plain Python tests it (tests/pure/, CTest label `plain`).

- files.py: reading text files and the add-on's one atomic writer (devices, FIFOs and links kept)
- timing.py: which scene frames a bake keys and what dance each one shows
- key_arrays.py: dances checked, and the (curves, keys, 2) arrays that keys.py hands to Blender
- channels.py: the channel map read the way the rigs and the keying need it
- glb_times.py: the key times of an exported .glb put in song seconds
- farm_arguments.py: the headless farm command's options (farm.py), read and checked
- body_parts.py: the body parts a breed may change, as the panel names them and as the core does
- lineage.py: how each generation was bred, where each dancer came from, the tree of branches
- breed_hover.py: what the viewport's breeding tool shows under the mouse (boxes, hover, its words)
- remembered.py: the last batch's results found again by their inputs (the kept dancer's grounding)

Rule: a module here imports the standard library, numpy and its siblings (relatively), never bpy and
nothing from the rest of the add-on.
"""
