"""Dance Evolution: breed dancing characters to a song inside Blender."""

# placeholder until the package is assembled
