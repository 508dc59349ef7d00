"""Dance Evolution's farm: a manifest of bakes and renders (MANIFEST.md beside this package), run as
Slurm array jobs or on this machine. Plain Python (3.11, no Blender): Blender runs only inside the
tasks, through tools/farm-bake.sh and the scripts in farm/blender/."""
