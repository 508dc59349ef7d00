"""Runs one task where it landed (a Slurm node, or this machine for the local engine), keeping its record
and its log in the work folder:

    python3 -m dancevo_farm.runner --engine slurm|local --work WORK (--task ID | --list FILE --index N)

A try: the task's earlier temporaries are removed, the record says "running", the work runs with its
output into logs/TASK.TRY.log, and its results are renamed into place only once complete. Then:
- done: the record says "done" (with the spec the outputs were made from); exit 0;
- bad input (exit 2 or 3 from the farm command or our Blender scripts: a missing armature, a scene with
  no camera): failed at once, since another try would fail the same way; exit 1;
- any other failure, while tries are left: "retrying"; on Slurm the task requeues itself
  (`scontrol requeue`: Slurm starts it again, perhaps on another node, after its credential lifetime),
  locally it exits EXIT_RETRY and the local engine starts it again; with no tries left, failed; exit 1;
- SIGTERM or SIGINT (scancel, a time limit, `farm.sh cancel`): the work is stopped, its temporaries
  removed, and the task is failed (cancelled), not retried; exit 143.
A try that ended without a word (its node died, or it was killed with SIGKILL) is counted as failed
by the next try, which Slurm starts when it requeues the job of a failed node.
"""

import argparse
import fractions
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import time

from . import plan as plan_module
from . import work as work_module

EXIT_RETRY = 75  # EX_TEMPFAIL: "try again", to the local engine
EXIT_CANCELLED = 128 + signal.SIGTERM
FINAL_CODES = {2: "a usage error", 3: "bad input"}  # the farm command's codes that no retry can change
KILL_AFTER_SECONDS = 10  # after SIGTERM, a child still running gets SIGKILL
# The atomic writer of the add-on (export/atomic.py) writes OUTPUT as .STEM-XXXXXXXX.tmp.EXT beside it
# (tempfile's 8 random characters); Blender saving a .blend adds "@" while it writes.
ATOMIC_TEMPORARY = r"\.{stem}-[a-z0-9_]{{8}}\.tmp{extension}@?"


class Runner:
    def __init__(self, work, plan, task, engine):
        self.work, self.plan, self.task, self.engine = work, plan, task, engine
        self.child, self.stop_signal, self.stop_time, self.requeueing = None, None, None, False
        self.log = None

    # --- one try ------------------------------------------------------------------------------------

    def run(self):
        task, record = self.task, self.work.record(self.task.id) or {}
        if record.get("submission") != self.plan["submission"]:
            record = {"task": task.id, "submission": self.plan["submission"], "tries": [],
                      "done_spec": record.get("done_spec")}
        if plan_module.is_done(task, record):
            record.update(state="done", done_spec=record.get("done_spec") or task.spec)
            self.work.write_record(task.id, record)
            print(f"dancevo-farm: {task.id}: already done")
            return 0
        tries = record["tries"]
        if record.get("state") == "running" and tries:
            tries[-1].update(end=time.time(), outcome="lost",
                             reason="the try ended without a report (its node failed, or it was killed)")
        number = len(tries) + 1
        if number > task.tries:
            return self._final(record, f"failed after {task.tries} tries: {tries[-1].get('reason', '')}")
        job = _slurm_job()
        this = {"try": number, "start": time.time(), "host": socket.gethostname(), "job": job,
                "log": self.work.log_path(task.id, number)}
        tries.append(this)
        record.update(state="running", pid=os.getpid(), host=this["host"], job=job)
        self._clean()
        self.work.write_record(task.id, record)
        for signum in (signal.SIGTERM, signal.SIGINT):
            signal.signal(signum, self._on_signal)
        with open(this["log"], "a", encoding="utf-8") as self.log:
            self.log.write(f"# dancevo farm: {task.label} ({task.id}), try {number} of {task.tries} on "
                           f"{this['host']}{f', Slurm job {job}' if job else ''}, "
                           f"{time.strftime('%Y-%m-%d %H:%M:%S')}\n")
            self.log.flush()
            code = self._work()
        this.update(end=time.time(), code=code)
        if code == 0:
            this["outcome"] = "done"
            record.update(state="done", done_spec=task.spec, seconds=round(this["end"] - this["start"], 3))
            self.work.write_record(task.id, record)
            return 0
        self._clean()
        this["reason"] = self._reason(code, this["log"])
        if self.stop_signal is not None:
            this["outcome"] = "cancelled"
            self._final(record, f"cancelled on try {number}: {this['reason']}", outcome_code=EXIT_CANCELLED)
            return EXIT_CANCELLED
        if code in FINAL_CODES:
            this["outcome"] = "failed"
            return self._final(record, f"{FINAL_CODES[code]}, not retried: {this['reason']}")
        if number >= task.tries:
            this["outcome"] = "failed"
            return self._final(record, f"failed after {number} {'try' if number == 1 else 'tries'}: "
                                       f"{this['reason']}")
        this["outcome"] = "retry"
        record["state"] = "retrying"
        self.work.write_record(task.id, record)
        return self._again(record)

    def _final(self, record, reason, outcome_code=1):
        record.update(state="failed", reason=reason)
        self.work.write_record(self.task.id, record)
        print(f"dancevo-farm: {self.task.id}: {reason}", file=sys.stderr)
        return outcome_code

    def _again(self, record):
        """Another try: the local engine starts it; on Slurm the job requeues itself."""
        if self.engine != "slurm":
            return EXIT_RETRY
        job_id = os.environ.get("SLURM_JOB_ID")
        self.requeueing = True  # the requeue stops this job with SIGTERM: expected now
        requeue = subprocess.run(["scontrol", "requeue", job_id or "?"], capture_output=True, text=True)
        if requeue.returncode != 0:
            self.requeueing = False
            return self._final(record, f"could not requeue job {job_id} for another try: "
                                       f"{(requeue.stderr or requeue.stdout).strip()}")
        print(f"dancevo-farm: {self.task.id}: requeued job {job_id} for try {len(record['tries']) + 1}")
        sys.stdout.flush()
        time.sleep(60)  # Slurm now stops this job (SIGTERM, see _on_signal) and queues it again
        return 0

    def _on_signal(self, signum, _frame):
        if self.requeueing:  # the requeue's own stop: the record is written, nothing runs
            os._exit(0)
        if self.stop_signal is None:
            self.stop_signal, self.stop_time = signum, time.monotonic()
        if self.child is not None and self.child.poll() is None:
            _signal_group(self.child.pid, signal.SIGTERM)

    # --- the work of each kind ----------------------------------------------------------------------

    def _work(self):
        try:
            return {"bake": self._bake, "render": self._render, "assemble": self._assemble}[self.task.kind]()
        except OSError as error:  # renaming or removing our own files: another try may do better
            self._say(f"dancevo-farm: error: {getattr(error, 'filename', '') or ''}: {error.strerror or error}")
            return 4

    def _bake(self):
        run = self.task.run
        code = self.call(run["argv"], env=dict(os.environ, **run["env"]))
        if code == 0:
            missing = [path for path in self.task.outputs if not os.path.isfile(path)]
            if missing:
                self._say(f"dancevo-farm: error: {missing[0]}: the farm command ended well but did not write it")
                return 4
        return code

    def _render(self):
        run = self.task.run
        partial = self._partial_folder()
        os.makedirs(partial)
        code = self.call([run["blender"], "-b", "--factory-startup", run["blend"], "-t", str(run["threads"]),
                          "--python-exit-code", "1", "--python", run["script"], "--", run["blend"], partial,
                          str(run["first"]), str(run["last"])])
        if code != 0:
            return code
        for frame in range(run["first"], run["last"] + 1):  # each frame into place, whole
            name = plan_module.FRAME_NAME.format(frame)
            os.replace(os.path.join(partial, name), os.path.join(run["folder"], name))
        shutil.rmtree(partial)
        return 0

    def _assemble(self):
        run = self.task.run
        frames = plan_module.frame_paths(run["folder"], run["first"], run["last"])
        missing = [path for path in frames if not os.path.isfile(path)]
        if missing:
            self._say(f"dancevo-farm: error: {missing[0]}: {len(missing)} of the {len(frames)} frames are missing "
                      "(their render tasks did not finish)")
            return 3
        partial = self._partial_folder()
        os.makedirs(partial)
        info, sound = os.path.join(partial, "scene.json"), os.path.join(partial, "sound.wav")
        code = self.call([run["blender"], "-b", "--factory-startup", run["blend"], "--python-exit-code", "1",
                          "--python", run["script"], "--", run["blend"], str(run["first"]), str(run["last"]),
                          info] + ([sound] if run["audio"] else []))
        if code != 0:
            return code
        scene = work_module.read_json(info)
        rate = fractions.Fraction(scene["fps"]) / fractions.Fraction(scene["fps_base"]).limit_denominator(1000)
        count = run["last"] - run["first"] + 1
        video = os.path.join(partial, "video.mp4")
        # Exactly the frames first..last (the reading stops half a frame before the next one would start),
        # and the sound of exactly their span.
        command = [run["ffmpeg"], "-nostdin", "-hide_banner", "-loglevel", "error", "-y",
                   "-framerate", f"{rate.numerator}/{rate.denominator}", "-start_number", str(run["first"]),
                   "-t", f"{float((count - 0.5) / rate):.6f}", "-i", os.path.join(run["folder"], "frame_%06d.png")]
        if run["audio"]:
            command += ["-t", f"{float(count / rate):.6f}", "-i", sound]
        command += ["-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "18",
                    "-threads", str(run["threads"])]
        if run["audio"]:
            command += ["-c:a", "aac", "-b:a", "192k"]
        command += ["-map_metadata", "-1", "-movflags", "+faststart", "-f", "mp4", video]
        code = self.call(command)
        if code != 0:
            return code
        os.replace(video, run["video"])
        shutil.rmtree(partial)
        return 0

    # --- helpers ------------------------------------------------------------------------------------

    def _partial_folder(self):
        """A private folder for this task's unfinished files, beside its outputs (the same file system,
        so that renaming them into place is atomic)."""
        folder = self.task.run["folder"] if self.task.kind == "render" else os.path.dirname(self.task.outputs[0])
        return os.path.join(folder, f".{self.task.id}.partial")

    def _clean(self):
        """Remove what an unfinished try of this task may have left: its partial folder, and the atomic
        writer's temporaries of its outputs (a Blender killed mid-write cannot remove them itself)."""
        if self.task.kind in ("render", "assemble"):
            shutil.rmtree(self._partial_folder(), ignore_errors=True)
            return
        for output in self.task.outputs:
            folder = os.path.dirname(output)
            stem, extension = os.path.splitext(os.path.basename(output))
            pattern = re.compile(ATOMIC_TEMPORARY.format(stem=re.escape(stem), extension=re.escape(extension)))
            for name in os.listdir(folder) if os.path.isdir(folder) else []:
                if pattern.fullmatch(name):
                    try:
                        os.remove(os.path.join(folder, name))
                    except FileNotFoundError:
                        pass

    def _say(self, line):
        self.log.write(line + "\n")
        self.log.flush()

    def call(self, argv, env=None):
        """Run one program of the task with its output in the log; its exit code, or -SIGNAL."""
        if self.stop_signal is not None:
            return -self.stop_signal
        self._say("# " + " ".join(_quote(part) for part in argv))
        try:
            self.child = subprocess.Popen(argv, stdout=self.log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                          env=env, start_new_session=True)
        except OSError as error:
            self._say(f"dancevo-farm: error: {argv[0]}: cannot run it ({error.strerror or error})")
            return 4
        while True:
            try:
                code = self.child.wait(timeout=0.5)
                break
            except subprocess.TimeoutExpired:
                if self.stop_time is not None and time.monotonic() - self.stop_time > KILL_AFTER_SECONDS:
                    _signal_group(self.child.pid, signal.SIGKILL)
        if self.stop_signal is not None:
            _signal_group(self.child.pid, signal.SIGKILL)  # anything it left behind
        self.log.flush()
        return code

    def _reason(self, code, log_path):
        if self.stop_signal is not None:
            return f"stopped by {signal.Signals(self.stop_signal).name} (scancel, farm.sh cancel or its time limit)"
        what = f"killed by {signal.Signals(-code).name}" if code < 0 else f"exit {code}"
        return f"{what}: {error_lines(log_path)}"


def error_lines(log_path, most=3):
    """The last error lines of a log (our programs' "...: error: ..." lines, Blender's "Error: ..."),
    or its last line: what a person needs to see first."""
    try:
        with open(log_path, "rb") as handle:
            handle.seek(0, os.SEEK_END)
            handle.seek(max(0, handle.tell() - 65536))
            lines = [line.strip() for line in handle.read().decode("utf-8", "replace").splitlines()]
    except OSError:
        return "(no log)"
    lines = [line for line in lines if line and not line.startswith("# ")]
    errors = [line for line in lines if re.search(r"(^|: )error: |^Error: |Traceback|Exception", line)]
    chosen = errors[-most:] or lines[-1:]
    return " | ".join(chosen) if chosen else "(the log is empty)"


def _signal_group(pid, signum):
    try:
        os.killpg(pid, signum)
    except (ProcessLookupError, PermissionError):
        pass


def _quote(text):
    return text if re.fullmatch(r"[\w@%+=:,./-]+", text) else "'" + text.replace("'", "'\\''") + "'"


def _slurm_job():
    array, index = os.environ.get("SLURM_ARRAY_JOB_ID"), os.environ.get("SLURM_ARRAY_TASK_ID")
    if array and index:
        return f"{array}_{index}"
    return os.environ.get("SLURM_JOB_ID")


def main(argv=None):
    parser = argparse.ArgumentParser(prog="dancevo_farm.runner", description="Run one task of a farm plan.")
    parser.add_argument("--engine", choices=("slurm", "local"), required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--task")
    parser.add_argument("--list", help="a file of task ids, one a line (a Slurm array's)")
    parser.add_argument("--index", type=int, help="the line (from 0) of --list: the array index")
    options = parser.parse_args(argv)
    work = work_module.WorkFolder(options.work)
    plan = work.plan()
    if plan is None:
        print(f"dancevo-farm: error: {work.plan_path}: no plan (was the manifest submitted?)", file=sys.stderr)
        return 1
    task_id = options.task
    if options.list is not None:
        with open(options.list, encoding="utf-8") as handle:
            ids = handle.read().split()
        if options.index is None or not 0 <= options.index < len(ids):
            print(f"dancevo-farm: error: {options.list}: no task at index {options.index}", file=sys.stderr)
            return 1
        task_id = ids[options.index]
    if task_id not in plan["tasks"]:
        print(f"dancevo-farm: error: {work.plan_path}: no task {task_id!r} (the plan was replaced by a later "
              "submission?)", file=sys.stderr)
        return 1
    task = plan_module.Task.from_json(plan["tasks"][task_id])
    return Runner(work, plan, task, options.engine).run()


if __name__ == "__main__":
    sys.exit(main())
