"""The add-on's operators (bpy.ops.dancevo.*), registered automatically (see dance_evolution/__init__).

- new_population(song, seed): hear the song, make the scene, a random population, key the five rigs
- new_population_from_dancers(directory + files | filepaths, seed, song): start from saved dancers
- mutate(dancer 1..5, power, parts), crossover(dancer 1..5): breed from the picked dancer; parts: an
  enum-flag set of HEAD, TORSO, ARM_L, ARM_R, LEG_L, LEG_R (ARMS, LEGS, ALL as shorthand), only those change
- graft(dancer 1..5, parts): every other dancer takes the picked dancer's parts
- generation_back(), generation_forward(), go_to_generation(generation 1..): walk the generations, any
  generation of any branch (nothing is lost)
- save_dancer(dancer 1..5, filepath), load_dancer(filepath, dancer 1..5): dancer files
- return_to_population(index), delete_kept_population(index): the kept populations (library.py)
- export, contact_sheet, preview_mp4, show_pulses: files and pictures
operators/breed_tool.py (the modal click-to-breed tool; breed_overlay.py draws its highlight and the kept
dancer's mark, breed_picking.py finds the dancer under the mouse) and jobs.py (long operators run as jobs the window
stays alive in, Esc cancels) live here too.
"""
