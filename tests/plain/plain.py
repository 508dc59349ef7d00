"""What the plain-Python tests share: the add-on's bpy-free subpackage (addon/dance_evolution/pure/),
imported on its own as the top-level package `pure`, so that a module there which reached into the rest
of the add-on (and so into bpy) fails to import here. The tests run under /usr/bin/python3, no Blender.

DANCEVO_ADDON_SOURCE (set by CTest) is the add-on's source folder, addon/dance_evolution/.
"""

import os
import sys

REPOSITORY = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
ADDON_SOURCE = os.environ.get("DANCEVO_ADDON_SOURCE") or os.path.join(REPOSITORY, "addon", "dance_evolution")

if ADDON_SOURCE not in sys.path:
    sys.path.insert(0, ADDON_SOURCE)
