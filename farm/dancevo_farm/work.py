"""The work folder of a manifest (by default NAME.farm beside it, on the shared file system): what was
submitted, what each task did, and each try's log. Every record is a small JSON file replaced atomically,
so a reader on another node never sees half of one.

    plan.json                  the tasks of the last submission, as the nodes run them
    submissions/<NNNN>.json    each submission: engine, time, tasks, and the Slurm jobs that run them
    arrays/<NNNN>-<JOB>.txt    a Slurm array's tasks, one a line (line i + 1 is array index i)
    scripts/<NNNN>-<JOB>.sh    the batch script each Slurm job runs
    tasks/TASK.json            one task's record: state, tries, each try's end and reason
    logs/TASK.TRY.log          what one try printed (Blender's output included)
    logs/slurm-JOB_INDEX.out   what Slurm itself caught of the batch script
"""

import json
import os
import tempfile


def write_json(path, value):
    """Write `value` as JSON to `path` through a temporary file beside it, flushed to disk, then renamed."""
    folder = os.path.dirname(path)
    handle, temporary = tempfile.mkstemp(prefix=f".{os.path.basename(path)}-", suffix=".tmp", dir=folder)
    try:
        with os.fdopen(handle, "w", encoding="utf-8") as stream:
            json.dump(value, stream, indent=1, sort_keys=True)
            stream.write("\n")
            stream.flush()
            os.fsync(stream.fileno())
        os.chmod(temporary, 0o644)
        os.replace(temporary, path)
    except BaseException:
        if os.path.exists(temporary):
            os.remove(temporary)
        raise


def read_json(path):
    """The JSON value in `path`, or None when there is no such file."""
    try:
        with open(path, encoding="utf-8") as handle:
            return json.load(handle)
    except FileNotFoundError:
        return None


class WorkFolder:
    def __init__(self, path):
        self.path = path
        self.plan_path = os.path.join(path, "plan.json")
        self.tasks = os.path.join(path, "tasks")
        self.logs = os.path.join(path, "logs")
        self.submissions = os.path.join(path, "submissions")
        self.arrays = os.path.join(path, "arrays")
        self.scripts = os.path.join(path, "scripts")

    def create(self):
        for folder in (self.tasks, self.logs, self.submissions, self.arrays, self.scripts):
            os.makedirs(folder, exist_ok=True)

    def record_path(self, task_id):
        return os.path.join(self.tasks, f"{task_id}.json")

    def record(self, task_id):
        return read_json(self.record_path(task_id))

    def write_record(self, task_id, record):
        write_json(self.record_path(task_id), record)

    def log_path(self, task_id, attempt):
        return os.path.join(self.logs, f"{task_id}.{attempt}.log")

    def submission_numbers(self):
        if not os.path.isdir(self.submissions):
            return []
        return sorted(int(name[:-5]) for name in os.listdir(self.submissions)
                      if name.endswith(".json") and name[:-5].isdigit())

    def submission(self, number):
        return read_json(os.path.join(self.submissions, f"{number:04d}.json"))

    def latest_submission(self):
        numbers = self.submission_numbers()
        return self.submission(numbers[-1]) if numbers else None

    def write_submission(self, record):
        write_json(os.path.join(self.submissions, f"{record['number']:04d}.json"), record)

    def next_submission_number(self):
        numbers = self.submission_numbers()
        return numbers[-1] + 1 if numbers else 1

    def plan(self):
        return read_json(self.plan_path)

    def write_plan(self, plan):
        write_json(self.plan_path, plan)
