"""The "Dance" tab of the 3D View's sidebar. Panels only draw; every action is an operator.

Top to bottom, in the order an animator works:
- song.py: Song (the file, what the core heard in it) and its Advanced sub-panel (hearing options);
- population.py: New Population (seed; random, or from saved dancers);
- breeding.py: Breed (the breeding tool, mutation power, the body parts a breed changes, the generation
  with back, forward and go to), its Lineage sub-panel (how the generation was bred, the kept dancer,
  where each dancer came from, the tree of branches) and Dancers (Mutate, Cross Over, Graft, Save, Load: a
  row each, a button per dancer);
- baking.py: Bake and its Bone Map sub-panel; export.py: Export; pictures.py: Pictures.
Every panel class in these modules is registered
automatically (dance_evolution/__init__.py), a sub-panel after its bl_parent_id; bl_order fixes the tab's
order whatever order the modules are registered in.
"""
