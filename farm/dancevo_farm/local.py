"""The local engine: the same tasks on this machine, N at a time, each in its own runner process (the
very runner a Slurm node uses), each started once the tasks it needs are done. A task that asks for
another try (runner.EXIT_RETRY) is started again; one that fails leaves what waits for it unrun.

It runs in the foreground and prints a line as each task ends. SIGINT or SIGTERM to it (Ctrl-C, or
`farm.sh cancel`) stops the running tasks (they record themselves as cancelled) and starts no more.
"""

import os
import signal
import subprocess
import sys
import time

from . import runner as runner_module
from . import status as status_module

FARM_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
POLL_SECONDS = 0.05


def process_start(pid):
    """The start time of process `pid` in clock ticks since boot (/proc/PID/stat field 22), or None: with
    the pid it tells this run from a later process that happens to get the same pid."""
    try:
        with open(f"/proc/{pid}/stat", encoding="ascii") as handle:
            return int(handle.read().rsplit(")", 1)[1].split()[19])
    except (OSError, IndexError, ValueError):
        return None


def alive(submission):
    """True while the local run of `submission` is at work."""
    return submission is not None and submission.get("pid") is not None and "ended" not in submission and \
        process_start(submission["pid"]) == submission.get("pid_start")


def live_of(submission, work):
    """The status module's view of a local run: its tasks are running (if their record says so) or
    pending while the run is alive, ended once it is not."""
    running = alive(submission)

    def live(task_id):
        if not running:
            return status_module.Live("ended")
        record = work.record(task_id) or {}
        state = record.get("state") if record.get("submission") == submission["number"] else None
        if state in ("failed", "done"):
            return status_module.Live("ended")
        return status_module.Live("running" if state == "running" else "pending")
    return live


def run(tasks, to_run, work, jobs, say=print):
    """Run the tasks whose ids are in `to_run`: "done" when all of them are, "failed" when one failed,
    "stopped" after SIGINT or SIGTERM."""
    waiting = [task for task in tasks if task.id in to_run]
    done = {task.id for task in tasks if task.id not in to_run}
    running, failed, stop = {}, set(), []
    total, finished = len(waiting), 0

    def on_signal(signum, _frame):
        stop.append(signum)
        for process in running.values():
            if process.poll() is None:
                process.send_signal(signal.SIGTERM)

    previous = {signum: signal.signal(signum, on_signal) for signum in (signal.SIGTERM, signal.SIGINT)}
    environment = dict(os.environ, PYTHONPATH=os.pathsep.join(filter(None, [FARM_DIR, os.environ.get("PYTHONPATH")])))
    try:
        while waiting or running:
            for task in list(waiting):
                if stop or len(running) >= jobs:
                    break
                if any(need in failed for need in task.needs):
                    waiting.remove(task)
                    failed.add(task.id)
                    finished += 1
                    say(f"[{finished}/{total}] not run   {task.label}: it waits for a task that failed")
                elif all(need in done for need in task.needs):
                    waiting.remove(task)
                    running[task.id] = subprocess.Popen(
                        [sys.executable, "-m", "dancevo_farm.runner", "--engine", "local", "--work", work.path,
                         "--task", task.id], env=environment, stdin=subprocess.DEVNULL)
            if stop and not running:
                break
            time.sleep(POLL_SECONDS)
            for task_id, process in list(running.items()):
                code = process.poll()
                if code is None:
                    continue
                del running[task_id]
                task = next(task for task in tasks if task.id == task_id)
                if code == runner_module.EXIT_RETRY and not stop:
                    waiting.insert(0, task)
                    say(f"[{finished}/{total}] retrying {task.label}")
                    continue
                finished += 1
                record = work.record(task_id) or {}
                if code == 0:
                    done.add(task_id)
                    seconds = record.get("seconds")
                    say(f"[{finished}/{total}] done      {task.label}" + (f" ({seconds:.1f} s)" if seconds else ""))
                else:
                    failed.add(task_id)
                    say(f"[{finished}/{total}] failed    {task.label}: {record.get('reason', f'exit {code}')}")
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)
    return "stopped" if stop else "failed" if failed or waiting else "done"
