"""The Slurm engine: the tasks to run become array jobs, each task an element running the runner.

- bakes: one array (one per set of resources, when bakes ask for different ones);
- renders: one array per render, a task per chunk of frames, after the bake that writes its .blend
  (`--dependency=afterok:BAKEJOB_INDEX`);
- assembly: one job per video, after its render's array (`--dependency=afterok:RENDERJOB`).
Every job has `--requeue` (a task requeues itself for another try, and Slurm requeues one whose node
failed), `--kill-on-invalid-dep=yes` (what waits for a task that finally failed is cancelled, not left
pending for ever), a Slurm log per task in the work folder, and runs in the work folder.

Nothing is submitted until every job has passed `sbatch --test-only` (partition, account, resources);
if a real submission still fails, the jobs already submitted are cancelled.
"""

import dataclasses
import os
import shlex
import shutil
import subprocess
import sys

from . import status as status_module

COMMANDS = ("sbatch", "squeue", "scancel", "scontrol", "sinfo")
TIMEOUT_SECONDS = 120  # Slurm's clients retry an unreachable controller for a while before giving up
FARM_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WAITING_STATES = {"PENDING", "REQUEUED", "REQUEUE_HOLD", "REQUEUE_FED", "CONFIGURING", "RESV_DEL_HOLD",
                  "SUSPENDED", "STOPPED"}
RUNNING_STATES = {"RUNNING", "COMPLETING", "SIGNALING", "STAGE_OUT", "RESIZING"}


class Unreachable(Exception):
    """Slurm cannot be asked: its commands are missing or its controller does not answer."""


class Refused(Exception):
    """Slurm would not take the jobs; the message names each job and why."""


@dataclasses.dataclass
class Job:
    name: str  # bake, render-NAME, assemble-NAME: also its file names
    tasks: list  # plan.Task, in array index order
    resources: dict
    array: bool
    needs: list = dataclasses.field(default_factory=list)  # (job name, array index or None) to wait for
    id: str = ""


def _environment_hint():
    conf = os.environ.get("SLURM_CONF")
    return f" (SLURM_CONF={conf})" if conf else ""


def _run(argv):
    try:
        return subprocess.run(argv, capture_output=True, text=True, timeout=TIMEOUT_SECONDS, stdin=subprocess.DEVNULL)
    except subprocess.TimeoutExpired:
        raise Unreachable(f"{argv[0]} did not answer within {TIMEOUT_SECONDS} s{_environment_hint()}") from None
    except OSError as error:
        raise Unreachable(f"{argv[0]}: cannot run it ({error.strerror or error})") from None


def _last_line(run):
    lines = [line.strip() for line in (run.stderr + "\n" + run.stdout).splitlines() if line.strip()]
    return lines[-1] if lines else f"exit {run.returncode}"


def partitions():
    """The cluster's partitions; Unreachable when Slurm cannot be asked."""
    missing = [name for name in COMMANDS if shutil.which(name) is None]
    if missing:
        raise Unreachable(f"Slurm's commands are not installed here ({', '.join(missing)} not on PATH): install "
                          "the Slurm client (Debian: slurm-client), or use --engine local")
    run = _run(["sinfo", "-h", "-o", "%R"])
    if run.returncode != 0:
        raise Unreachable(f"cannot reach the Slurm controller{_environment_hint()}: {_last_line(run)}")
    return set(run.stdout.split())


def jobs_for(tasks, to_run):
    """The jobs that run the tasks in `to_run`, in the order they must be submitted."""
    jobs, bake_groups = [], {}
    for task in tasks:
        if task.id in to_run and task.kind == "bake":
            key = tuple(sorted((k, tuple(v) if isinstance(v, list) else v) for k, v in task.resources.items()))
            bake_groups.setdefault(key, []).append(task)
    for number, group in enumerate(bake_groups.values(), start=1):
        jobs.append(Job(name="bake" if number == 1 else f"bake-{number}", tasks=group, resources=group[0].resources,
                        array=True))
    where = {task.id: (job.name, index) for job in jobs for index, task in enumerate(job.tasks)}
    renders = {}
    for task in tasks:
        if task.id in to_run and task.kind == "render":
            renders.setdefault(task.id.split(".")[1], []).append(task)
    for name, chunks in renders.items():
        needs = sorted({where[need] for task in chunks for need in task.needs if need in where})
        job = Job(name=f"render-{name}", tasks=chunks, resources=chunks[0].resources, array=True, needs=needs)
        jobs.append(job)
        where.update({task.id: (job.name, index) for index, task in enumerate(chunks)})
    for task in tasks:
        if task.id in to_run and task.kind == "assemble":
            needs = sorted({(where[need][0], None) for need in task.needs if need in where})
            jobs.append(Job(name=f"assemble-{task.id.split('.')[1]}", tasks=[task], resources=task.resources,
                            array=False, needs=needs))
    return jobs


def _resource_options(resources):
    options = [f"--cpus-per-task={resources['cpus']}"]
    for key, option in (("memory", "--mem"), ("time", "--time"), ("partition", "--partition"),
                        ("account", "--account")):
        if resources.get(key):
            options.append(f"{option}={resources[key]}")
    return options + list(resources.get("sbatch") or ())


def check(jobs, known_partitions, manifest_path):
    """Every problem Slurm would have with the jobs, one a line, found without submitting anything."""
    problems = []
    for job in jobs:
        where = f"{manifest_path}:{job.tasks[0].line}: {job.tasks[0].label}" + \
                (f" and {len(job.tasks) - 1} more of job {job.name}" if len(job.tasks) > 1 else "")
        partition = job.resources.get("partition")
        if partition and partition not in known_partitions:
            problems.append(f"{where}: the cluster has no partition {partition!r} "
                            f"(it has {', '.join(sorted(known_partitions)) or 'none'})")
            continue
        array = [f"--array=0-{len(job.tasks) - 1}"] if job.array else []
        run = _run(["sbatch", "--test-only", "--job-name=dancevo-check", *array, *_resource_options(job.resources),
                    "--wrap=true"])
        if run.returncode != 0:
            problems.append(f"{where}: Slurm refuses its job: {_last_line(run)}")
    return problems


def _script(job, work, number):
    """The batch script of a job: the runner, on the task of its array index, with the Python that submits
    (tools/farm.sh picks the system's /usr/bin/python3: a pyenv shim would put its own Python before
    Blender's on PATH)."""
    listing = os.path.join(work.arrays, f"{number:04d}-{job.name}.txt")
    with open(listing, "w", encoding="utf-8") as handle:
        handle.write("".join(f"{task.id}\n" for task in job.tasks))
    which = (f"--list {shlex.quote(listing)} --index \"$SLURM_ARRAY_TASK_ID\"" if job.array
             else f"--task {shlex.quote(job.tasks[0].id)}")
    path = os.path.join(work.scripts, f"{number:04d}-{job.name}.sh")
    with open(path, "w", encoding="utf-8") as handle:
        handle.write(f"#!/bin/sh\n# dancevo farm: job {job.name} of submission {number} (written by tools/farm.sh)\n"
                     f"PYTHONPATH={shlex.quote(FARM_DIR)}${{PYTHONPATH:+:$PYTHONPATH}}\nexport PYTHONPATH\n"
                     f"exec {shlex.quote(sys.executable)} -m dancevo_farm.runner --engine slurm "
                     f"--work {shlex.quote(work.path)} {which}\n")
    return path


def submit(jobs, work, number, manifest_name, limit=None):
    """Submit the jobs in order, each after the jobs it needs; returns their records. Refused (after
    cancelling what was submitted) when sbatch fails."""
    ids, submitted = {}, []
    for job in jobs:
        options = ["sbatch", "--parsable", f"--job-name=dancevo-{manifest_name}-{job.name}", f"--chdir={work.path}",
                   "--requeue", "--kill-on-invalid-dep=yes", "--open-mode=append",
                   *_resource_options(job.resources)]
        if job.array:
            throttle = f"%{limit}" if limit else ""
            options += [f"--array=0-{len(job.tasks) - 1}{throttle}",
                        f"--output={os.path.join(work.logs, f'slurm-{job.name}-%A_%a.out')}"]
        else:
            options.append(f"--output={os.path.join(work.logs, f'slurm-{job.name}-%j.out')}")
        if job.needs:
            options.append("--dependency=afterok:" + ":".join(
                ids[name] + (f"_{index}" if index is not None else "") for name, index in job.needs))
        run = _run(options + [_script(job, work, number)])
        if run.returncode != 0:
            if submitted:
                _run(["scancel"] + submitted)
            raise Refused(f"sbatch refused job {job.name}: {_last_line(run)}"
                          + (f" (cancelled the jobs already submitted: {', '.join(submitted)})" if submitted else ""))
        job.id = ids[job.name] = run.stdout.strip().split(";")[0]
        submitted.append(job.id)
    return [{"name": job.name, "id": job.id, "array": job.array, "tasks": [task.id for task in job.tasks]}
            for job in jobs]


def queue():
    """{Slurm job key ("12_3" for an array element, "15" for a job): Live} of this user's jobs that Slurm
    still remembers (ended ones for MinJobAge, 5 minutes by default)."""
    run = _run(["squeue", "--me", "-h", "-r", "-t", "all", "-o", "%i|%T|%r|%N"])
    if run.returncode != 0:
        raise Unreachable(f"cannot reach the Slurm controller{_environment_hint()}: {_last_line(run)}")
    found = {}
    for line in run.stdout.splitlines():
        parts = line.strip().split("|")
        if len(parts) != 4:
            continue
        key, state, reason, node = parts
        state = state.split()[0]
        if state in WAITING_STATES:
            live = status_module.Live("pending", reason=reason, job=key)
        elif state in RUNNING_STATES:
            live = status_module.Live("running", node=node, job=key)
        else:
            live = status_module.Live("ended", reason=reason, slurm_state=state, job=key)
        found[key] = live
    return found


def live_of(submission):
    """The status module's view of a Slurm submission: task id -> Live (or None when Slurm forgot it)."""
    known = queue()
    keys = {}
    for job in submission.get("jobs", []):
        for index, task_id in enumerate(job["tasks"]):
            keys[task_id] = f"{job['id']}_{index}" if job["array"] else job["id"]

    def live(task_id):
        key = keys.get(task_id)
        found = known.get(key) if key else None
        if found is None and key:
            return status_module.Live("ended", job=key)
        return found
    return live


def cancel(submission):
    """scancel every job of the submission; returns their ids."""
    ids = [job["id"] for job in submission.get("jobs", [])]
    if ids:
        run = _run(["scancel"] + ids)
        if run.returncode != 0:
            raise Unreachable(f"scancel failed{_environment_hint()}: {_last_line(run)}")
    return ids
