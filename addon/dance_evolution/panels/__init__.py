"""The "Dance" tab of the 3D View's sidebar. Panels only draw; every action is an operator.

Top to bottom, in the order an animator works:
- song.py: Song (the file, what the core heard in it) and its Advanced sub-panel (hearing options);
- population.py: New Population (seed; random, or from saved dancers);
- breeding.py: Breed (the breeding tool, mutation power, the generation with back and forward) and
  Dancers (per dancer: Mutate, Cross Over, Save, Load).
Each module lists its classes, parents before children, in `classes`; bl_order fixes the tab's order
whatever order the modules are registered in.
"""

classes = ()
