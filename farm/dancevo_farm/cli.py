"""tools/farm.sh: submit a manifest's bakes and renders to Slurm or to this machine, see where they
stand, cancel them.

    farm.sh submit MANIFEST [--engine slurm|local] [--jobs N]
    farm.sh status MANIFEST [--json] [--wait] [--interval S]
    farm.sh cancel MANIFEST

Exit codes: 0 done (submit: submitted, or everything was already done; local: everything done; status:
everything done); 1 a task failed or was not run; 2 usage; 3 bad input (the manifest, a file it names,
a program it needs), before anything was submitted; 4 Slurm cannot be reached or refuses the jobs (then
nothing stays submitted), or the manifest's last submission is still running; 5 (status) still running.
Errors are one line each, "dancevo-farm: error: FILE:LINE: problem".
"""

import argparse
import json
import os
import signal
import socket
import sys
import time

from . import local, manifest as manifest_module, plan as plan_module, preflight, slurm
from . import status as status_module
from .work import WorkFolder

PROGRAM = "dancevo-farm"
OK, FAILED, USAGE, BAD_INPUT, CANNOT_SUBMIT, IN_PROGRESS = 0, 1, 2, 3, 4, 5


class Stop(Exception):
    def __init__(self, code, lines):
        super().__init__("\n".join(lines))
        self.code, self.lines = code, list(lines)


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise Stop(USAGE, [f"usage error: {message} (see --help)"])


def parser():
    p = _Parser(prog="farm.sh", description="Run a manifest of bakes and renders on Slurm or on this machine "
                                            "(format: farm/MANIFEST.md).")
    commands = p.add_subparsers(dest="command", required=True)
    submit = commands.add_parser("submit", help="submit what is not done yet")
    status = commands.add_parser("status", help="each task: done, running, pending, failed or not submitted")
    cancel = commands.add_parser("cancel", help="cancel the last submission's jobs")
    for command in (submit, status, cancel):
        command.add_argument("manifest", help="the manifest (.json)")
        command.add_argument("--engine", choices=("slurm", "local"),
                             help="slurm (the default for submit) or local; status and cancel use the last "
                                  "submission's")
    submit.add_argument("--jobs", type=int, help="local: tasks at once (default: this machine's cores); "
                                                 "slurm: at most N tasks of each array at once (default: no limit)")
    status.add_argument("--json", action="store_true", help="one JSON document instead of the table")
    status.add_argument("--wait", action="store_true", help="print the progress line until nothing is running "
                                                            "or pending, then the table")
    status.add_argument("--interval", type=float, default=5.0, help="seconds between looks with --wait (5)")
    return p


def _load(path):
    try:
        manifest = manifest_module.read(path)
    except manifest_module.BadManifest as error:
        raise Stop(BAD_INPUT, [f"error: {problem}" for problem in error.problems]) from None
    return manifest, WorkFolder(manifest.work)


def _live(submission, work):
    if submission is None:
        return lambda _task_id: None
    if submission["engine"] == "local":
        return local.live_of(submission, work)
    try:
        return slurm.live_of(submission)
    except slurm.Unreachable as error:
        raise Stop(CANNOT_SUBMIT, [f"error: {error} (asking about submission {submission['number']})"]) from None


def _statuses(manifest, work, tasks=None):
    tasks = tasks if tasks is not None else plan_module.tasks(manifest)
    submission = work.latest_submission()
    return submission, status_module.statuses(tasks, work, submission, _live(submission, work))


def _check_engine(options, submission):
    if options.engine and submission and submission["engine"] != options.engine:
        raise Stop(USAGE, [f"usage error: the last submission of this manifest ran on {submission['engine']}, "
                           f"not {options.engine}"])


def submit(options, say):
    manifest, work = _load(options.manifest)
    engine = options.engine or "slurm"
    if options.jobs is not None and options.jobs < 1:
        raise Stop(USAGE, [f"usage error: --jobs {options.jobs}: needs at least 1"])
    problems = preflight.check(manifest, plan_module.tasks(manifest))
    if problems:
        raise Stop(BAD_INPUT, [f"error: {problem}" for problem in problems])
    tasks = plan_module.tasks(manifest)  # with the programs' checked paths
    try:
        known_partitions = slurm.partitions() if engine == "slurm" else None
    except slurm.Unreachable as error:
        raise Stop(CANNOT_SUBMIT, [f"error: {error}"]) from None
    previous, found = _statuses(manifest, work, tasks) if os.path.isdir(work.path) else (None, [])
    if status_module.in_flight(found):
        busy = [s.task.label for s in found if s.state in (status_module.RUNNING, status_module.PENDING)]
        raise Stop(CANNOT_SUBMIT, [f"error: {manifest.path}: submission {previous['number']} ({previous['engine']}) "
                                   f"is still at work ({_count(len(busy), 'task')} running or pending, e.g. "
                                   f"{busy[0]}): "
                                   "wait for it (status --wait) or cancel it first"])
    records = {task.id: work.record(task.id) for task in tasks} if os.path.isdir(work.tasks) else {}
    to_run = plan_module.to_run(tasks, records)
    if not to_run:
        say(f"{PROGRAM}: nothing to do: the {len(tasks)} tasks of {manifest.path} are done")
        return OK
    jobs = slurm.jobs_for(tasks, to_run) if engine == "slurm" else None
    if engine == "slurm":
        try:
            refused = slurm.check(jobs, known_partitions, manifest.path)
        except slurm.Unreachable as error:
            raise Stop(CANNOT_SUBMIT, [f"error: {error}"]) from None
        if refused:
            raise Stop(CANNOT_SUBMIT, [f"error: {problem}" for problem in refused])
    _make_output_folders(manifest)
    work.create()
    number = work.next_submission_number()
    work.write_plan({"submission": number, "manifest": manifest.path, "engine": engine,
                     "tasks": {task.id: task.to_json() for task in tasks}})
    record = {"number": number, "engine": engine, "manifest": manifest.path, "time": time.time(),
              "host": socket.gethostname(), "tasks": [task.id for task in tasks if task.id in to_run]}
    done = len(tasks) - len(to_run)
    say(f"{PROGRAM}: submission {number} of {manifest.path}: {_count(len(to_run), 'task')} to run"
        + (f" ({done} already done)" if done else ""))
    if engine == "slurm":
        try:
            record["jobs"] = slurm.submit(jobs, work, number, manifest.name, options.jobs)
        except (slurm.Refused, slurm.Unreachable) as error:
            record.update(jobs=[], cancelled=True, refused=str(error))
            work.write_submission(record)
            raise Stop(CANNOT_SUBMIT, [f"error: {error}"]) from None
        work.write_submission(record)
        for job in record["jobs"]:
            say(f"{PROGRAM}: job {job['id']}: {job['name']} ({_count(len(job['tasks']), 'task')})")
        say(f"{PROGRAM}: see it with: tools/farm.sh status {options.manifest}")
        return OK
    record.update(pid=os.getpid(), pid_start=local.process_start(os.getpid()))
    work.write_submission(record)
    jobs_at_once = options.jobs or os.cpu_count() or 1
    say(f"{PROGRAM}: running on this machine, {jobs_at_once} at a time")
    outcome = local.run(tasks, to_run, work, jobs_at_once, say=say)
    record.update(ended=time.time(), cancelled=outcome == "stopped")
    work.write_submission(record)
    _, found = _statuses(manifest, work, tasks)
    for line in status_module.table(found) + [status_module.progress_line(found)]:
        say(line)
    return OK if outcome == "done" else FAILED


def _count(number, noun):
    return f"{number} {noun}{'' if number == 1 else 's'}"


def _make_output_folders(manifest):
    folders = {os.path.dirname(path) for bake in manifest.bakes for path in bake.outputs.values()}
    folders |= {render.folder for render in manifest.renders}
    folders |= {os.path.dirname(render.video) for render in manifest.renders if render.video}
    for folder in sorted(folders):
        try:
            os.makedirs(folder, exist_ok=True)
        except OSError as error:
            raise Stop(BAD_INPUT, [f"error: {folder}: cannot make the output folder ({error.strerror or error})"])


def status(options, say):
    manifest, work = _load(options.manifest)
    tasks = plan_module.tasks(manifest)
    submission, found = _statuses(manifest, work, tasks)
    _check_engine(options, submission)
    shown = None
    while options.wait and status_module.in_flight(found):
        line = status_module.progress_line(found)
        if line != shown:
            say(line)
            shown = line
        time.sleep(options.interval)
        submission, found = _statuses(manifest, work, tasks)
    if options.json:
        say(json.dumps({"manifest": manifest.path, "work": work.path,
                        "submission": submission and {k: submission.get(k) for k in ("number", "engine", "time",
                                                                                         "jobs", "cancelled")},
                        "counts": status_module.counts(found), "tasks": [s.to_json() for s in found]}, indent=1))
    else:
        if submission:
            jobs = ", ".join(f"{job['id']} ({job['name']})" for job in submission.get("jobs", []))
            say(f"{manifest.path}: submission {submission['number']} on {submission['engine']}, "
                f"{time.strftime('%Y-%m-%d %H:%M:%S', time.localtime(submission['time']))}"
                + (f", jobs {jobs}" if jobs else "") + (" (cancelled)" if submission.get("cancelled") else ""))
        else:
            say(f"{manifest.path}: never submitted")
        for line in status_module.table(found) + [status_module.progress_line(found)]:
            say(line)
    tally = status_module.counts(found)
    if tally[status_module.RUNNING] or tally[status_module.PENDING]:
        return IN_PROGRESS
    return OK if tally[status_module.DONE] == len(found) else FAILED


def cancel(options, say):
    manifest, work = _load(options.manifest)
    submission = work.latest_submission()
    _check_engine(options, submission)
    if submission is None:
        say(f"{PROGRAM}: {manifest.path} was never submitted: nothing to cancel")
        return OK
    submission["cancelled"] = True
    work.write_submission(submission)
    if submission["engine"] == "local":
        if local.alive(submission):
            os.kill(submission["pid"], signal.SIGTERM)
            say(f"{PROGRAM}: stopping the local run (pid {submission['pid']})")
        else:
            say(f"{PROGRAM}: the local run of submission {submission['number']} is not running")
        return OK
    try:
        ids = slurm.cancel(submission)
    except slurm.Unreachable as error:
        raise Stop(CANNOT_SUBMIT, [f"error: {error}"]) from None
    say(f"{PROGRAM}: cancelled jobs {', '.join(ids)} of submission {submission['number']}")
    return OK


def main(argv=None, say=print):
    try:
        options = parser().parse_args(argv)
        return {"submit": submit, "status": status, "cancel": cancel}[options.command](options, say)
    except SystemExit as done:  # --help
        return done.code if isinstance(done.code, int) else USAGE
    except Stop as stop:
        for line in stop.lines:
            print(f"{PROGRAM}: {line}", file=sys.stderr)
        return stop.code
    except KeyboardInterrupt:
        return 130
