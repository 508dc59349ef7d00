"""The outside tools the export tests run: the Khronos glTF-Validator (node, tests/addon/validator/),
assimp (Debian's assimp-utils), and fresh Blenders that import an exported file again (this machine's,
or Blender 5.2 in the Debian sid chroot of tools/blender-chroot.sh). No TestCase here.
"""

import json
import os
import shutil
import subprocess

import export_helpers as e
import test_operators_helpers as h

HERE = os.path.dirname(os.path.abspath(__file__))
VALIDATE_JS = os.path.join(HERE, "validator", "validate.js")
INSTALL_HINT = "run tools/install-deps.sh, which installs node, assimp-utils and the validator"


def validator_report(path):
    """The validator's JSON report on `path`. Everything it needs is found from HERE (in a chroot of
    tools/blender-chroot.sh: /src/tests/addon/validator/node_modules, read-only) and node from PATH;
    it writes nothing but its report on stdout."""
    if not os.path.isdir(os.path.join(HERE, "validator", "node_modules", "gltf-validator")):
        raise AssertionError(f"the glTF-Validator is not installed in {HERE}/validator: {INSTALL_HINT}")
    node = shutil.which("node") or shutil.which("nodejs")
    if node is None:
        raise AssertionError(f"node is not on PATH ({os.environ.get('PATH', '')}): {INSTALL_HINT}")
    run = subprocess.run([node, VALIDATE_JS, path], capture_output=True, text=True, timeout=300, cwd=folder_of(path))
    if run.returncode not in (0, 1):
        raise AssertionError(f"the validator did not run on {path}: {run.stderr}")
    return json.loads(run.stdout)


def assimp_animation(path, folder):
    """assimp's reading of an FBX, as its own JSON export ("assjson"): the list of animations."""
    if shutil.which("assimp") is None:
        raise AssertionError(f"assimp is not installed: {INSTALL_HINT}")
    out = os.path.join(folder, os.path.basename(path) + ".assjson")
    run = subprocess.run(["assimp", "export", path, out, "-fassjson"], capture_output=True, text=True,
                         timeout=300, cwd=folder)  # a log, if any, beside the output: never in the project
    if run.returncode != 0:
        raise AssertionError(f"assimp could not read {path}: {run.stdout[-2000:]} {run.stderr[-2000:]}")
    with open(out) as handle:
        return json.load(handle)["animations"]


def folder_of(path):
    return os.path.dirname(os.path.abspath(path))


CHROOT = os.path.join(os.environ.get("DANCEVO_CHROOT_CACHE", "/var/cache/dancevo-chroots"), "sid")
CHROOT_SOURCE = "/src"  # where tools/blender-chroot.sh mounts the project (read-only)


def inside_a_chroot():
    """True when these tests run inside a chroot of tools/blender-chroot.sh (which cannot start another):
    the project is at /src, or this process's root is not init's."""
    if h.ROOT == CHROOT_SOURCE:
        return True
    try:
        return os.stat("/") != os.stat("/proc/1/root")
    except OSError:  # /proc/1/root is not ours to look at: no sign either way
        return False


def reimport(kind, path, frames, folder, fps, in_chroot=False):
    """Import `path` into a fresh Blender (a subprocess, without the add-on) and read its poses at the
    exported `frames`; fps: (render.fps, fps_base). With in_chroot, Debian sid's Blender 5.2
    (tools/blender-chroot.sh: the project at /src, `folder` at /out). Blender's glTF importer puts time t
    at frame t * fps, and the .glb has song time 0 (exported frame 1) at t = 0: so exported frame f is
    imported frame f - 1. The FBX importer (its defaults) puts time t at frame t * fps + 1, and the FBX
    has song time 0 at t = 0 too: exported frame f is imported frame f."""
    shift = -1 if kind == "glb" else 0
    out = os.path.join(folder, f"reimport-{os.path.basename(path)}.json")
    if in_chroot:
        if inside_a_chroot():
            raise AssertionError(f"{path}: already inside a chroot (the project at {h.ROOT}): cannot start one")
        shutil.copy(path, folder)
        script = e.REIMPORT_SCRIPT.format(helpers_dir="/src/tests/addon", kind=kind, fps=fps, frames=list(frames),
                                          path="/out/" + os.path.basename(path), out="/out/" + os.path.basename(out),
                                          shift=shift)
        with open(os.path.join(folder, "reimport.py"), "w") as handle:
            handle.write(script)
        run = subprocess.run([os.path.join(h.ROOT, "tools", "blender-chroot.sh"), "blender", "sid", "--python",
                              "/out/reimport.py"], capture_output=True, text=True, timeout=600,
                             env=dict(os.environ, DANCEVO_CHROOT_OUTPUT=folder))
    else:
        script = e.REIMPORT_SCRIPT.format(helpers_dir=HERE, kind=kind, path=path, frames=list(frames), out=out,
                                          fps=fps, shift=shift)
        run = h.run_blender(script)
    if run.returncode != 0 or not os.path.exists(out):
        raise AssertionError(f"the re-import of {path} failed: {run.stdout[-3000:]} {run.stderr[-3000:]}")
    with open(out) as handle:
        return json.load(handle)
