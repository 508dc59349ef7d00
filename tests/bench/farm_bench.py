"""Benchmark of the farm (tools/farm.sh): four bakes of one dancer onto a Mixamo-named rig (a .glb each)
run one after another with the farm command (the serial time), with the local engine at --jobs 1 and
--jobs 2, and as a Slurm array on a single-node cluster of this machine's cores (started here, as the
tests start it; root only). Medians of --repeat runs, each as a ratio to the serial median of the same
run (the machine is shared: compare within one run). Then what one task costs besides its work:
Blender starting with the add-on and the scene (a bake refused at its first check), and the time from
submitting to the first task starting, locally and on Slurm, and from a task's end to the next one's
start with one local worker.

    python3 tests/bench/farm_bench.py [--repeat 5] [--frames 1:1440] [--song SONG] [--no-slurm]

(DANCEVO_ADDON_DIR: the packaged add-on, default build/addon. The song defaults to the shared
chipdisko.ogg, 158 s, else the demo song.)
"""

import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "farm"))

import farm_testing as t  # noqa: E402
import slurm_cluster  # noqa: E402

BAKES = 4
SHARED_SONG = os.path.join(t.ROOT, "..", "shared", "media", "supertux_chipdisko.ogg")


def manifest(folder, scenes, song, frames):
    bakes = [{"name": f"bake{n}", "scene": "mixamo.blend", "dancer": "dancer.json", "song": song,
              "armature": t.RIG, "map": "mixamo", "frames": frames, "outputs": {"glb": f"out/bake{n}.glb"}}
             for n in range(1, BAKES + 1)]
    return t.write_manifest(folder, scenes, {
        "format": "dancevo-farm-manifest", "version": 1, "name": "bench", "blender": t.BLENDER,
        "addon": t.ADDON_DIR, "resources": {"bake": {"cpus": 1, "memory": "2G"}}, "bakes": bakes})


def timed(argv, env=None, expect=0):
    start = time.perf_counter()
    run = subprocess.run(argv, capture_output=True, text=True, env=env, timeout=3600)
    seconds = time.perf_counter() - start
    if run.returncode != expect:
        raise SystemExit(f"{' '.join(argv[:3])}...: exit {run.returncode}: {run.stdout[-2000:]} {run.stderr[-2000:]}")
    return seconds


def serial(folder, scenes, song, frames):
    path = manifest(folder, scenes, song, frames)
    with open(path) as handle:
        bakes = json.load(handle)["bakes"]
    os.makedirs(os.path.join(folder, "out"), exist_ok=True)
    env = dict(os.environ, BLENDER=t.BLENDER, DANCEVO_ADDON_DIR=t.ADDON_DIR)
    start = time.perf_counter()
    for bake in bakes:
        timed([os.path.join(t.ROOT, "tools", "farm-bake.sh"), os.path.join(folder, "mixamo.blend"),
               "--dancer", os.path.join(folder, "dancer.json"), "--song", song, "--armature", t.RIG,
               "--map", "mixamo", "--frames", frames, "--glb", os.path.join(folder, bake["outputs"]["glb"])], env)
    return time.perf_counter() - start


def tries(folder):
    return sorted((t.record(folder, f"bake.bake{n}", name="album")["tries"][0] for n in range(1, BAKES + 1)),
                  key=lambda attempt: attempt["start"])


def first_start(folder, since):
    """Seconds from `since` to the earliest start of a task's first try."""
    return tries(folder)[0]["start"] - since


def gaps(folder):
    """Seconds between one task's end and the next one's start (one worker: the engine's own time)."""
    found = tries(folder)
    return [later["start"] - earlier["end"] for earlier, later in zip(found, found[1:])]


def local(folder, scenes, song, frames, jobs):
    path = manifest(folder, scenes, song, frames)
    since = time.time()
    seconds = timed([t.FARM, "submit", path, "--engine", "local", "--jobs", str(jobs)])
    return seconds, first_start(folder, since)


def on_slurm(cluster, folder, scenes, song, frames):
    path = manifest(folder, scenes, song, frames)
    start, since = time.perf_counter(), time.time()
    timed([t.FARM, "submit", path], env=cluster.env)
    timed([t.FARM, "status", path, "--wait", "--interval", "0.2"], env=cluster.env)
    return time.perf_counter() - start, first_start(folder, since)


def median(values):
    return statistics.median(values)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--frames", default="1:1440", help="the frames each bake keys (default 1:1440, 60 s)")
    parser.add_argument("--song", default=SHARED_SONG if os.path.isfile(SHARED_SONG) else t.DEMO_SONG)
    parser.add_argument("--no-slurm", action="store_true")
    options = parser.parse_args()
    slurm = not options.no_slurm and os.geteuid() == 0
    top = tempfile.mkdtemp(prefix="dancevo-farm-bench-")
    os.chmod(top, 0o755)
    scenes = os.path.join(top, "scenes")
    cluster = None
    try:
        t.make_scenes(scenes)
        if slurm:
            cluster = slurm_cluster.SingleNodeCluster(os.path.join(top, "cluster")).start()
            print(f"Slurm node: {cluster.hardware['CPUs']} CPUs, {cluster.hardware['RealMemory']} MB")
        print(f"{BAKES} bakes of frames {options.frames} to {os.path.basename(options.song)}, "
              f"{options.repeat} runs, on {os.cpu_count()} cores")
        results = {"serial": [], "local --jobs 1": [], "local --jobs 2": [], "slurm": []}
        latency, between = {"local": [], "slurm": []}, []
        modes = ["serial", "local --jobs 1", "local --jobs 2"] + (["slurm"] if cluster else [])
        for run in range(options.repeat):
            folder = os.path.join(top, f"run{run}")
            # Each run starts with another mode, so that the other users' load drifting during a run
            # does not always favour the same one.
            for mode in modes[run % len(modes):] + modes[:run % len(modes)]:
                where = os.path.join(folder, mode.replace(" --jobs ", ""))
                if mode == "serial":
                    seconds = serial(where, scenes, options.song, options.frames)
                elif mode == "slurm":
                    seconds, wait = on_slurm(cluster, where, scenes, options.song, options.frames)
                    latency["slurm"].append(wait)
                else:
                    seconds, wait = local(where, scenes, options.song, options.frames, int(mode[-1]))
                    latency["local"].append(wait)
                    if mode.endswith("1"):
                        between += gaps(where)
                results[mode].append(seconds)
            print(f"run {run + 1} (load average {os.getloadavg()[0]:.1f}): "
                  + ", ".join(f"{name} {values[-1]:.1f} s ({values[-1] / results['serial'][-1]:.2f})"
                              for name, values in results.items() if values))
        print("\n| what | median | median of each run's ratio to its serial time |\n|---|---|---|")
        for name, values in results.items():
            if values:
                ratios = [value / serial_time for value, serial_time in zip(values, results["serial"])]
                print(f"| {BAKES} bakes, {name} | {median(values):.1f} s | {median(ratios):.2f} |")
        bare = [timed([t.BLENDER, "-b", "--factory-startup", "--python-expr", "pass"]) for _ in range(5)]
        env = dict(os.environ, BLENDER=t.BLENDER, DANCEVO_ADDON_DIR=t.ADDON_DIR)
        refused = [timed([os.path.join(t.ROOT, "tools", "farm-bake.sh"), os.path.join(scenes, "mixamo.blend"),
                          "--dancer", os.path.join(scenes, "dancer.json"), "--song", options.song, "--armature",
                          "Nobody", "--map", "mixamo", "--glb", os.path.join(top, "never.glb")], env, expect=3)
                   for _ in range(5)]
        print("\n| a task's overhead | median |\n|---|---|")
        print(f"| Blender starting and quitting (`blender -b --factory-startup`) | {median(bare):.2f} s |")
        print(f"| a bake refused at its first check (Blender, the add-on, the scene) | {median(refused):.2f} s |")
        print(f"| local: submit to the first task's start | {median(latency['local']):.2f} s |")
        if latency["slurm"]:
            print(f"| Slurm, idle node: submit to the first task's start | {median(latency['slurm']):.2f} s |")
        print(f"| local, one worker: from a task's end to the next one's start | {median(between):.2f} s |")
    finally:
        if cluster:
            cluster.stop()
        shutil.rmtree(top, True)


if __name__ == "__main__":
    main()
