"""The programs a manifest's tasks run, checked on this machine before anything is submitted: Blender
(it must start and say it is Blender), ffmpeg (when a video is assembled), the farm command and the
packaged add-on (when something is baked). On a cluster they must be at the same paths on the nodes
(a shared installation), or the manifest says "check_blender": false for a Blender only the nodes have.
"""

import os
import shutil
import subprocess

from . import plan as plan_module

VERSION_TIMEOUT_SECONDS = 120


def _program(manifest, key, value):
    """(absolute path, problem): a name is looked up on PATH, a path is relative to the manifest."""
    where = f"{manifest.path}:{manifest.lines.get(key, 1)}"
    if os.sep in value:
        path = os.path.abspath(os.path.join(os.path.dirname(manifest.path), os.path.expanduser(value)))
        if not (os.path.isfile(path) and os.access(path, os.X_OK)):
            return None, f"{where}: {key} {path} is not a program (no such executable file)"
        return path, None
    path = shutil.which(value)
    if path is None:
        return None, f"{where}: {key} {value!r} is not on PATH ({os.environ.get('PATH', '')}): install it, or give " \
                     f"its path as \"{key}\" in the manifest"
    return os.path.abspath(path), None


def blender_version(path):
    """The first line Blender prints for --version, or raises ValueError saying why not."""
    try:
        run = subprocess.run([path, "-b", "--factory-startup", "--version"], capture_output=True, text=True,
                             timeout=VERSION_TIMEOUT_SECONDS, stdin=subprocess.DEVNULL)
    except (OSError, subprocess.TimeoutExpired) as error:
        raise ValueError(f"cannot run it ({getattr(error, 'strerror', None) or error})") from None
    first = next((line.strip() for line in run.stdout.splitlines() if line.strip()), "")
    if run.returncode != 0 or not first.startswith("Blender"):
        raise ValueError(f"it is not Blender (exit {run.returncode}, it printed {first[:80]!r})")
    return first


def check(manifest, tasks):
    """Problems (one a line); on success `manifest.blender` and `.ffmpeg` become absolute paths."""
    problems = []
    kinds = {task.kind for task in tasks}
    if manifest.check_blender:
        path, problem = _program(manifest, "blender", manifest.blender)
        if problem is None:
            try:
                blender_version(path)
                manifest.blender = path
            except ValueError as error:
                problem = f"{manifest.path}:{manifest.lines.get('blender', 1)}: blender {path}: {error}"
        if problem:
            problems.append(problem)
    if "assemble" in kinds:
        path, problem = _program(manifest, "ffmpeg", manifest.ffmpeg)
        if problem:
            problems.append(problem)
        else:
            manifest.ffmpeg = path
    if "bake" in kinds:
        if not os.access(plan_module.FARM_BAKE, os.X_OK):
            problems.append(f"{plan_module.FARM_BAKE}: the farm command is missing or not executable")
        if not os.path.isfile(os.path.join(manifest.addon, "dance_evolution", "__init__.py")):
            problems.append(f"{manifest.path}:{manifest.lines.get('addon', 1)}: {manifest.addon}: no packaged add-on "
                            "there (build it with tools/build.sh, or give its folder as \"addon\")")
    return problems
