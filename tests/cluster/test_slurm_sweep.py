"""cosim sweep --slurm against a real single-node Slurm (CTest label `cluster`):
the test writes a slurm.conf for this host, starts munged, slurmctld and
slurmd itself (Debian's munge and slurm-wlm, scripts/setup installs them),
submits a two-point sweep of the C-9 structure in free fall as a job array,
waits for it, and collects the table with `cosim sweep --collect`; every
daemon it started is stopped at the end. About 30 s.
"""
import csv
import json
import os
import shutil
import signal
import socket
import subprocess
import tempfile
import time
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
BIN = os.environ.get("COSIM_BIN", os.path.join(ROOT, "build", "bin"))
COSIM = os.path.join(BIN, "cosim")
G = 9.80665
DAEMONS = ["munged", "slurmctld", "slurmd", "sbatch", "squeue", "sinfo", "mungekey"]


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def which(name):
    return shutil.which(name) or shutil.which(name, path="/usr/sbin:/usr/bin:/sbin")


class LocalSlurm:
    """munged + slurmctld + slurmd for this host, all files under `root`."""

    def __init__(self, root):
        self.root = root
        self.host = socket.gethostname().split(".")[0]
        self.processes = []
        for d in ("state", "spool", "munge"):
            os.makedirs(os.path.join(root, d), exist_ok=True)
        self.munge_socket = os.path.join(root, "munge", "munge.socket")
        self.conf = os.path.join(root, "slurm.conf")
        cpus = os.cpu_count() or 2
        with open(self.conf, "w") as f:
            f.write("\n".join([
                "ClusterName=cosimtest",
                "SlurmctldHost=%s(127.0.0.1)" % self.host,
                "SlurmctldPort=%d" % free_port(),
                "SlurmdPort=%d" % free_port(),
                "SlurmUser=root", "SlurmdUser=root",
                "AuthType=auth/munge", "CredType=cred/munge",
                "AuthInfo=socket=%s" % self.munge_socket,
                "StateSaveLocation=%s/state" % root,
                "SlurmdSpoolDir=%s/spool" % root,
                "SlurmctldPidFile=%s/slurmctld.pid" % root,
                "SlurmdPidFile=%s/slurmd.pid" % root,
                "SlurmctldLogFile=%s/slurmctld.log" % root,
                "SlurmdLogFile=%s/slurmd.log" % root,
                "ProctrackType=proctrack/linuxproc", "TaskPlugin=task/none",
                "SelectType=select/cons_tres", "SelectTypeParameters=CR_Core",
                "MpiDefault=none", "ReturnToService=2", "SchedulerType=sched/backfill",
                "JobCompType=jobcomp/none", "JobAcctGatherType=jobacct_gather/none",
                "AccountingStorageType=accounting_storage/none",
                "NodeName=%s NodeAddr=127.0.0.1 CPUs=%d State=UNKNOWN" % (self.host, cpus),
                "PartitionName=cosim Nodes=%s Default=YES MaxTime=INFINITE State=UP" % self.host,
                ""]))
        self.env = dict(os.environ, SLURM_CONF=self.conf)

    def start(self):
        key = os.path.join(self.root, "munge", "munge.key")
        subprocess.run([which("mungekey"), "--create", "--keyfile", key], check=True, capture_output=True)
        os.chmod(key, 0o600)
        self.processes.append(subprocess.Popen(
            [which("munged"), "-F", "--force", "--key-file", key, "--socket", self.munge_socket,
             "--pid-file", os.path.join(self.root, "munge", "munged.pid"),
             "--log-file", os.path.join(self.root, "munge", "munged.log"),
             "--seed-file", os.path.join(self.root, "munge", "munged.seed")],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        self.wait_for(lambda: os.path.exists(self.munge_socket), "munged's socket")
        for daemon in ("slurmctld", "slurmd"):
            self.processes.append(subprocess.Popen([which(daemon), "-D", "-f", self.conf], env=self.env,
                                                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        self.wait_for(lambda: self.query("sinfo", "-h", "-o", "%T").strip() == "idle", "an idle node (sinfo)", 60)

    def query(self, *args):
        done = subprocess.run([which(args[0]), *args[1:]], env=self.env, capture_output=True, text=True)
        return done.stdout if done.returncode == 0 else ""

    def wait_for(self, condition, what, timeout=20):
        end = time.time() + timeout
        while time.time() < end:
            if condition():
                return
            for p in self.processes:
                if p.poll() is not None:
                    raise RuntimeError("%s exited (%d) while waiting for %s; logs in %s" %
                                       (p.args[0], p.returncode, what, self.root))
            time.sleep(0.25)
        raise RuntimeError("timed out waiting for %s; logs in %s" % (what, self.root))

    def stop(self):
        for p in reversed(self.processes):
            if p.poll() is None:
                p.send_signal(signal.SIGTERM)
        for p in reversed(self.processes):
            try:
                p.wait(timeout=10)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()


@unittest.skipUnless(all(which(d) for d in DAEMONS), "munge and slurm-wlm are not installed (scripts/setup)")
@unittest.skipUnless(os.geteuid() == 0, "slurmd runs jobs as their users: starting it needs root")
class SlurmSweep(unittest.TestCase):
    def test_array_and_collect(self):
        root = tempfile.mkdtemp(prefix="cosim-slurm-")
        self.addCleanup(shutil.rmtree, root, True)
        slurm = LocalSlurm(root)
        self.addCleanup(slurm.stop)
        slurm.start()

        sweep_file = os.path.join(root, "masses.json")
        with open(sweep_file, "w") as f:
            json.dump({"base_case": os.path.join(ROOT, "configs", "c9_free_fall.json"),
                       "set": {"run.t_end_s": 0.05},
                       "parameters": [{"path": "structure.payload_mass_kg", "values": [10, 30]}]}, f)
        out = os.path.join(root, "sweep")
        submitted = subprocess.run([COSIM, "sweep", sweep_file, "--slurm", "--out", out, "--partition", "cosim",
                                    "--time", "00:05:00"], env=slurm.env, capture_output=True, text=True,
                                   timeout=60)
        self.assertEqual(submitted.returncode, 0, submitted.stdout + submitted.stderr)
        self.assertIn("Submitted batch job", submitted.stdout)
        with open(os.path.join(out, "sweep.sbatch")) as f:
            script = f.read()
        self.assertIn("#SBATCH --array=0-1", script)
        self.assertIn("#SBATCH --partition=cosim", script)

        slurm.wait_for(lambda: all(os.path.exists(os.path.join(out, p, "summary.json")) for p in ("p000", "p001"))
                       and not slurm.query("squeue", "-h").strip(), "the array's two tasks", 100)
        collected = subprocess.run([COSIM, "sweep", "--collect", out], capture_output=True, text=True, timeout=60)
        self.assertEqual(collected.returncode, 0, collected.stderr)
        with open(os.path.join(out, "sweep.csv"), newline="") as f:
            rows = list(csv.DictReader(f))
        self.assertEqual([r["status"] for r in rows], ["done", "done"])
        self.assertEqual([float(r["structure.payload_mass_kg"]) for r in rows], [10, 30])
        for r in rows:
            self.assertEqual(int(r["steps"]), 500)
            # free fall from rest over 0.05 s: no terminal rate (an empty column), and the mean descent rate
            # at the end, over the whole run here, g t_end / 2 (records every 1e-3 s)
            self.assertEqual(r["terminal_descent_rate_m_s"], "")
            with open(os.path.join(out, r["run_dir"], "summary.json")) as f:
                s = json.load(f)
            self.assertAlmostEqual(s["descent_rate_end_m_s"], G * 0.025, delta=2e-3 * G * 0.025)
        logs = [n for n in os.listdir(out) if n.startswith("slurm-") and n.endswith(".out")]
        self.assertEqual(len(logs), 2)

        # All done: a second submission submits nothing and writes the table.
        again = subprocess.run([COSIM, "sweep", sweep_file, "--slurm", "--out", out], env=slurm.env,
                               capture_output=True, text=True, timeout=60)
        self.assertEqual(again.returncode, 0, again.stderr)
        self.assertIn("are done", again.stdout)


if __name__ == "__main__":
    unittest.main()
