"""Where each task of a manifest stands: done, running, pending, failed, or not submitted; from the
outputs on disk, the tasks' records in the work folder and what the engine says (Slurm's queue, or
whether the local run is alive). Slurm without its accounting database (slurmdbd) forgets a job a few
minutes after it ends, so the records, written by the tasks themselves, are what lasts.
"""

import dataclasses
import os
import time

from . import plan as plan_module

DONE, RUNNING, PENDING, FAILED, MISSING = "done", "running", "pending", "failed", "not submitted"
ORDER = (DONE, RUNNING, PENDING, FAILED, MISSING)


@dataclasses.dataclass
class Live:
    """What the engine says of one task: "pending" (with Slurm's reason), "running" (on `node`), or
    "ended" (Slurm's final state if it still remembers it, e.g. CANCELLED), or None: never heard of."""
    state: str
    reason: str = ""
    node: str = ""
    slurm_state: str = ""
    job: str = ""


@dataclasses.dataclass
class TaskStatus:
    task: plan_module.Task
    state: str
    detail: str
    job: str = ""
    log: str = ""
    tries: int = 0

    def to_json(self):
        return {"id": self.task.id, "kind": self.task.kind, "label": self.task.label, "state": self.state,
                "detail": self.detail, "job": self.job, "log": self.log, "tries": self.tries}


def _tries(record):
    return len(record.get("tries", [])) if record else 0


def _last_log(record):
    tries = record.get("tries", []) if record else []
    return tries[-1].get("log", "") if tries else ""


def _render_progress(task):
    """"7 of 12 frames" for a running render chunk (the frames Blender has written so far)."""
    partial = os.path.join(task.run["folder"], f".{task.id}.partial")
    try:
        written = sum(1 for name in os.listdir(partial) if name.endswith(".png"))
    except OSError:
        written = 0
    return f", {written} of {task.run['last'] - task.run['first'] + 1} frames"


def task_status(task, record, submission, live, failed):
    """The TaskStatus of one task. `submission`: the latest submission's record (or None); `live`: the
    engine's Live for it (or None); `failed`: {id: label} of the tasks already found failed (a task's
    needs come before it)."""
    if plan_module.is_done(task, record):
        seconds = record.get("seconds") if record else None
        detail = (f"in {seconds:.1f} s, try {_tries(record)}" if seconds is not None and record.get("state") == DONE
                  else "its outputs are there")
        return TaskStatus(task, DONE, detail, job=(record or {}).get("job") or "", log=_last_log(record),
                          tries=_tries(record))
    if submission is None or task.id not in submission.get("tasks", []):
        return TaskStatus(task, MISSING, "submit runs it")
    record = record if record and record.get("submission") == submission["number"] else None
    tries, log = _tries(record), _last_log(record)
    job = (live.job if live else "") or (record or {}).get("job") or ""
    state = record.get("state") if record else None
    of = f" of {task.tries}"
    if live is not None and live.state == "pending":
        if state == "retrying":
            last = record["tries"][-1]
            return TaskStatus(task, PENDING, f"waits for try {tries + 1}{of} ({live.reason}); try {tries}: "
                                             f"{last.get('reason', '')}", job, log, tries)
        return TaskStatus(task, PENDING, f"queued ({live.reason})" if live.reason else "queued", job, log, tries)
    if live is not None and live.state == "running":
        if state == "running":
            started = record["tries"][-1]["start"]
            progress = _render_progress(task) if task.kind == "render" else ""
            return TaskStatus(task, RUNNING, f"try {tries}{of} on {record.get('host')}, "
                                             f"{time.time() - started:.0f} s{progress}", job, log, tries)
        if state == "retrying":
            return TaskStatus(task, PENDING, f"requeued for try {tries + 1}{of}", job, log, tries)
        if state == "failed":  # the job is ending
            return TaskStatus(task, FAILED, record.get("reason", ""), job, log, tries)
        return TaskStatus(task, RUNNING, f"starting on {live.node}" if live.node else "starting", job, log, tries)
    # The engine has nothing running or queued for it any more.
    told = f" (Slurm: {live.slurm_state}{', ' + live.reason if live.reason not in ('', 'None') else ''})" \
        if live is not None and live.slurm_state else ""
    waited = [need for need in task.needs if need in failed]
    if state is None:
        if waited:
            return TaskStatus(task, FAILED, f"not run: it waits for {failed[waited[0]]}, which failed", job)
        if submission.get("cancelled"):
            return TaskStatus(task, FAILED, f"cancelled before it started{told}", job)
        return TaskStatus(task, FAILED, f"never ran{told or ': its job is gone'}", job)
    if state == "failed":
        return TaskStatus(task, FAILED, record.get("reason", "") + told, job, log, tries)
    if state == "running":
        return TaskStatus(task, FAILED, f"stopped while running try {tries}{told or ' (its run ended)'}",
                          job, log, tries)
    if state == "retrying":
        return TaskStatus(task, FAILED, f"try {tries} failed and the next never came{told}: "
                                        f"{record['tries'][-1].get('reason', '')}", job, log, tries)
    return TaskStatus(task, MISSING, "its outputs changed since it ran: submit runs it again", job, log, tries)


def statuses(tasks, work, submission, live_of):
    """TaskStatus of every task; `live_of(task_id)` -> Live or None."""
    failed, found = {}, []
    for task in tasks:  # each after what it needs
        status = task_status(task, work.record(task.id), submission, live_of(task.id), failed)
        if status.state == FAILED:
            failed[task.id] = task.label
        found.append(status)
    return found


def counts(found):
    tally = {state: 0 for state in ORDER}
    for status in found:
        tally[status.state] += 1
    return tally


def progress_line(found, width=30):
    tally, total = counts(found), len(found)
    filled = round(width * tally[DONE] / total) if total else width
    parts = [f"{tally[DONE]}/{total} done"] + [f"{tally[state]} {state}" for state in ORDER[1:] if tally[state]]
    percent = 100 * tally[DONE] // total if total else 100
    return f"progress: {', '.join(parts)}  [{'#' * filled}{'.' * (width - filled)}] {percent}%"


def table(found):
    """One line per task, then the failed ones' logs."""
    label_width = max((len(status.task.label) for status in found), default=10)
    lines = []
    for status in found:
        job = f" [job {status.job}]" if status.job and status.state in (RUNNING, PENDING, FAILED) else ""
        lines.append(f"{status.state:<13} {status.task.label:<{label_width}}  {status.detail}{job}")
    for status in found:
        if status.state == FAILED and status.log:
            lines.append(f"log of {status.task.label}: {status.log}")
    return lines


def in_flight(found):
    return any(status.state in (RUNNING, PENDING) for status in found)
