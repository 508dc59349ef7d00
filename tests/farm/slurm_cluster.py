"""A real single-node Slurm cluster on this machine, started and stopped by a test (or the benchmark):

    with SingleNodeCluster(folder) as cluster:   # needs root, slurm-wlm and munge (tools/install-deps.sh)
        subprocess.run(["sinfo"], env=cluster.env)

- munged with a key of its own, its socket in the cluster's folder;
- slurmctld and slurmd with a private slurm.conf (SlurmUser=root, proctrack/linuxproc, select/cons_tres
  on cores and memory), their own state and spool folders and two free ports on 127.0.0.1; the node is
  this machine's real cores and memory, as `slurmd -C` measures them; SLURM_CONF in `cluster.env`;
- a requeued job may start again after 5 s (AuthInfo cred_expire, 120 s by default), and the scheduler
  looks at pending jobs every 2 s (60 s by default): the tests wait for Slurm, not for its timers.

Stopping, whatever happened (an exception, a failed assertion, the test process being killed: each
daemon gets SIGTERM when its parent dies, PR_SET_PDEATHSIG): every job is cancelled, then the job
step daemons that still hold files in this cluster's spool folder, slurmd, slurmctld and munged are
stopped by their pids (SIGTERM, then SIGKILL after a grace time).
"""

import ctypes
import os
import re
import shutil
import signal
import socket
import subprocess
import time

DAEMONS = ("munged", "slurmctld", "slurmd")
PR_SET_PDEATHSIG = 1
START_TIMEOUT_SECONDS = 60
STOP_GRACE_SECONDS = 15


class ClusterError(RuntimeError):
    pass


def missing_programs():
    return [name for name in DAEMONS + ("sbatch", "squeue", "scancel", "scontrol", "sinfo")
            if shutil.which(name) is None]


def _free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def _die_with_parent():
    """In the child, before exec: SIGTERM when the process that started it dies."""
    ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGTERM)


def node_hardware():
    """`slurmd -C`'s own measure of this machine: {"CPUs": "2", "RealMemory": "24105", ...}."""
    run = subprocess.run(["slurmd", "-C"], capture_output=True, text=True, timeout=60)
    first = run.stdout.splitlines()[0] if run.stdout else ""
    fields = dict(re.findall(r"(\w+)=(\S+)", first))
    if run.returncode != 0 or "CPUs" not in fields or "RealMemory" not in fields:
        raise ClusterError(f"slurmd -C did not describe this node: {run.stdout} {run.stderr}")
    return fields


class SingleNodeCluster:
    def __init__(self, folder, name="dancevo-test"):
        self.folder, self.name = os.path.abspath(folder), name
        self.processes, self.env = {}, None
        self.node = socket.gethostname().split(".")[0]
        self.conf = os.path.join(self.folder, "slurm.conf")
        self.hardware = None

    # --- starting -----------------------------------------------------------------------------------

    def __enter__(self):
        try:
            self.start()
        except BaseException:
            self.stop()
            raise
        return self

    def __exit__(self, *_exception):
        self.stop()

    def start(self):
        missing = missing_programs()
        if missing:
            raise ClusterError(f"not installed: {', '.join(missing)} (run tools/install-deps.sh)")
        for sub in ("munge", "state", "spool", "log"):
            os.makedirs(os.path.join(self.folder, sub), exist_ok=True)
        closed = [parent for parent in _parents(self.folder) if not os.stat(parent).st_mode & 0o001]
        if closed:  # munged refuses a socket below a folder that others cannot pass through
            raise ClusterError(f"munged needs the folders above {self.folder} open to all (chmod o+x): "
                               f"{', '.join(closed)}")
        # munged refuses a socket folder that others cannot reach, and a key that others can read.
        for folder in (self.folder, os.path.join(self.folder, "munge")):
            os.chmod(folder, 0o755)
        os.makedirs(os.path.join(self.folder, "munge", "secret"), mode=0o700, exist_ok=True)
        key = os.path.join(self.folder, "munge", "secret", "munge.key")
        with open(key, "wb") as handle:
            handle.write(os.urandom(1024))
        os.chmod(key, 0o400)
        self.socket = os.path.join(self.folder, "munge", "munge.socket")
        self._spawn("munged", ["munged", "-F", f"--key-file={key}", f"--socket={self.socket}",
                               f"--pid-file={os.path.join(self.folder, 'munge', 'munged.pid')}",
                               f"--log-file={os.path.join(self.folder, 'log', 'munged.log')}",
                               f"--seed-file={os.path.join(self.folder, 'munge', 'secret', 'munged.seed')}"])
        self._wait_for(lambda: os.path.exists(self.socket), "munged to open its socket")
        self.hardware = node_hardware()
        self._write_conf()
        self.env = dict(os.environ, SLURM_CONF=self.conf)
        self._spawn("slurmctld", ["slurmctld", "-D", "-f", self.conf])
        self._spawn("slurmd", ["slurmd", "-D", "-f", self.conf, "-N", self.node])
        self._wait_for(self._node_idle, f"node {self.node} to be idle in sinfo")
        return self

    def _write_conf(self):
        hardware, folder = self.hardware, self.folder
        node = " ".join(f"{key}={hardware[key]}" for key in ("CPUs", "Boards", "SocketsPerBoard", "CoresPerSocket",
                                                          "ThreadsPerCore", "RealMemory") if key in hardware)
        lines = [
            f"ClusterName={self.name}",
            f"SlurmctldHost={self.node}(127.0.0.1)",
            f"SlurmctldPort={_free_port()}",
            f"SlurmdPort={_free_port()}",
            "AuthType=auth/munge", "CredType=cred/munge",
            f"AuthInfo=socket={self.socket},cred_expire=5",
            "SlurmUser=root", "SlurmdUser=root",
            f"StateSaveLocation={folder}/state", f"SlurmdSpoolDir={folder}/spool",
            f"SlurmctldPidFile={folder}/slurmctld.pid", f"SlurmdPidFile={folder}/slurmd.pid",
            f"SlurmctldLogFile={folder}/log/slurmctld.log", f"SlurmdLogFile={folder}/log/slurmd.log",
            "ProctrackType=proctrack/linuxproc", "TaskPlugin=task/none",
            "SelectType=select/cons_tres", "SelectTypeParameters=CR_Core_Memory",
            "MpiDefault=none", "SwitchType=switch/none",
            "AccountingStorageType=accounting_storage/none", "JobAcctGatherType=jobacct_gather/none",
            "JobCompType=jobcomp/none",
            "ReturnToService=2", "KillWait=5", "MinJobAge=600",
            "SchedulerType=sched/backfill", "SchedulerParameters=sched_interval=2,bf_interval=2",
            "DefMemPerCPU=1024",
            f"NodeName={self.node} NodeAddr=127.0.0.1 {node} State=UNKNOWN",
            "PartitionName=main Nodes=ALL Default=YES MaxTime=INFINITE State=UP",
        ]
        with open(self.conf, "w", encoding="utf-8") as handle:
            handle.write("# A single-node cluster for the farm tests (tests/farm/slurm_cluster.py)\n")
            handle.write("\n".join(lines) + "\n")

    def _spawn(self, name, argv):
        log = open(os.path.join(self.folder, "log", f"{name}.out"), "ab")
        try:
            self.processes[name] = subprocess.Popen(argv, stdout=log, stderr=subprocess.STDOUT,
                                                    stdin=subprocess.DEVNULL, preexec_fn=_die_with_parent)
        finally:
            log.close()

    def _node_idle(self):
        run = subprocess.run(["sinfo", "-h", "-n", self.node, "-o", "%T"], capture_output=True, text=True,
                             env=self.env, timeout=60)
        return run.returncode == 0 and run.stdout.strip() == "idle"

    def _wait_for(self, ready, what):
        deadline = time.monotonic() + START_TIMEOUT_SECONDS
        while not ready():
            for name, process in self.processes.items():
                if process.poll() is not None:
                    raise ClusterError(f"{name} stopped at start (exit {process.returncode}): {self.log_tail(name)}")
            if time.monotonic() > deadline:
                raise ClusterError(f"timed out waiting for {what}; logs: "
                                   + " | ".join(self.log_tail(name) for name in self.processes))
            time.sleep(0.2)

    def log_tail(self, name, lines=5):
        path = os.path.join(self.folder, "log", f"{name}.out")
        try:
            with open(path, encoding="utf-8", errors="replace") as handle:
                return f"{name}: " + " / ".join(handle.read().splitlines()[-lines:])
        except OSError:
            return f"{name}: (no log)"

    # --- using it -----------------------------------------------------------------------------------

    def run(self, *argv, check=True):
        """A Slurm command against this cluster."""
        run = subprocess.run(list(argv), capture_output=True, text=True, env=self.env, timeout=120)
        if check and run.returncode != 0:
            raise ClusterError(f"{' '.join(argv)}: exit {run.returncode}: {run.stderr.strip()}")
        return run

    def job_fields(self, job):
        """scontrol show job's fields of one job (or array element): {"JobState": "COMPLETED", ...}."""
        text = self.run("scontrol", "show", "job", "-o", str(job)).stdout
        return dict(re.findall(r"(\w+)=(\S*)", text.splitlines()[0])) if text.strip() else {}

    # --- stopping -----------------------------------------------------------------------------------

    def stop(self):
        if self.env is not None and self.processes.get("slurmctld") and self.processes["slurmctld"].poll() is None:
            subprocess.run(["scancel", "--user=root", "--full"], capture_output=True, env=self.env, timeout=60)
            deadline = time.monotonic() + STOP_GRACE_SECONDS
            while time.monotonic() < deadline:
                run = subprocess.run(["squeue", "-h", "-o", "%i"], capture_output=True, text=True, env=self.env,
                                     timeout=60)
                if run.returncode != 0 or not run.stdout.strip():
                    break
                time.sleep(0.5)
        for pid in self._step_daemons():
            _stop_pid(pid)
        for name in reversed(DAEMONS):
            process = self.processes.pop(name, None)
            if process is not None:
                _stop_process(process)

    def _step_daemons(self):
        """pids of slurmstepd processes with a file open in this cluster's spool folder."""
        spool, found = os.path.join(self.folder, "spool"), []
        for pid in filter(str.isdigit, os.listdir("/proc")):
            try:
                with open(f"/proc/{pid}/comm", encoding="ascii") as handle:
                    if handle.read().strip() != "slurmstepd":
                        continue
                if any(os.readlink(f"/proc/{pid}/fd/{fd}").startswith(spool) for fd in os.listdir(f"/proc/{pid}/fd")):
                    found.append(int(pid))
            except OSError:
                continue
        return found


def _parents(folder):
    """`folder`'s ancestors, from the nearest up to /."""
    found = []
    while os.path.dirname(folder) != folder:
        folder = os.path.dirname(folder)
        found.append(folder)
    return found


def _stop_process(process):
    if process.poll() is None:
        process.terminate()
        try:
            process.wait(timeout=STOP_GRACE_SECONDS)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait(timeout=STOP_GRACE_SECONDS)


def _stop_pid(pid):
    try:
        os.kill(pid, signal.SIGTERM)
        for _ in range(int(STOP_GRACE_SECONDS / 0.2)):
            time.sleep(0.2)
            os.kill(pid, 0)
        os.kill(pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
