"""What every Blender benchmark script shares: its own arguments (those after Blender's "--") and a timer.
Plain Python; the scripts import it from beside themselves."""

import sys
import time


def script_arguments(parser):
    """Parse the arguments Blender passes on to the script: those after "--" (none without it)."""
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    return parser.parse_args(argv)


def timed(function):
    """(seconds, result) of calling function() once, by the monotonic performance counter."""
    start = time.perf_counter()
    result = function()
    return time.perf_counter() - start, result
