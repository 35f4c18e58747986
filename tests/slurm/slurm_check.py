"""The SLURM profile run for real on a one-node SLURM started here (``make test-slurm``).

Starts munge and a one-node SLURM (Debian's slurmctld and slurmd; no accounting database,
``proctrack/linuxproc``, ``select/cons_tres``) with every file under a temporary directory (and,
while it runs, a link to its configuration at /etc/slurm/slurm.conf, where srun inside a job
looks; the test refuses to run where a SLURM is configured), runs the
smoke study through ``profiles/slurm`` in one copy of the workflow and locally (``profiles/default``)
in another, checks that their Tables 2 and 3 are equal to the digit (one thread per job: the runs
repeat exactly), prints how long each took, and stops the daemons by their own pid files.

With ``--kill-and-resume`` it also cancels the first ``simulate_case`` job once it has written a
checkpoint (``scancel``), reruns the workflow, and checks that the resumed run's history equals
the uninterrupted local run's.

With ``--chain`` it also runs case D's loading for CHAIN_CYCLES cycles as a chain of SLURM jobs
(``profiles/slurm/chain_case.sh``) with a one-minute wall-time limit, so that SLURM stops each job
at its limit and the next continues from the checkpoint; beside it the same loading runs
uninterrupted here. It checks that more than one job ran, that every job but the last ended at its
wall time (TIMEOUT), that the run is complete, and that its history is the uninterrupted one's.

    .venv/bin/python tests/slurm/slurm_check.py [--keep] [--kill-and-resume] [--chain | --only-chain]
"""
import argparse
import csv
import glob
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PARTITION = "local"
# where srun inside a job looks for the configuration (a job's environment does not carry
# SLURM_CONF through slurmd): a link to the temporary one while the test runs
SYSTEM_CONF = "/etc/slurm/slurm.conf"
WORKFLOW = ("Snakefile", "config.yaml", "configs", "rules", "schemas", "gesc", "theory", "continuum", "validation", "profiles",
            "yade_scripts", "analysis",
            "report")
TABLES = ("table2.csv", "table3.csv")
# the chain: about 3 s a cycle at the smoke scale, so three or four jobs of one minute each
CHAIN_CYCLES = 60
CHAIN_CHECKPOINT_EVERY = 2


def log(msg):
    sys.stdout.write("test-slurm: %s\n" % msg)
    sys.stdout.flush()


def slurm_conf(tmp, host, cpus, memory_mb, munge_socket):
    """slurm.conf of a one-node cluster whose state, spool, logs and pid files are under ``tmp``."""
    return "\n".join([
        "ClusterName=gesc-local",
        "SlurmctldHost=%s" % host,
        "SlurmUser=root",
        "SlurmdUser=root",
        "AuthType=auth/munge",
        "CredType=cred/munge",
        "AuthInfo=socket=%s" % munge_socket,
        "StateSaveLocation=%s/state" % tmp,
        "SlurmdSpoolDir=%s/spool" % tmp,
        "SlurmctldPidFile=%s/slurmctld.pid" % tmp,
        "SlurmdPidFile=%s/slurmd.pid" % tmp,
        "SlurmctldLogFile=%s/slurmctld.log" % tmp,
        "SlurmdLogFile=%s/slurmd.log" % tmp,
        "SlurmctldPort=16817",
        "SlurmdPort=16818",
        "ProctrackType=proctrack/linuxproc",
        "TaskPlugin=task/none",
        "SelectType=select/cons_tres",
        "SelectTypeParameters=CR_Core",
        "JobAcctGatherType=jobacct_gather/none",
        "AccountingStorageType=accounting_storage/none",
        "MpiDefault=none",
        "ReturnToService=2",
        # squeue (the status command without accounting) sees a finished job for this long
        "MinJobAge=600",
        "NodeName=%s CPUs=%d RealMemory=%d State=UNKNOWN" % (host, cpus, memory_mb),
        "PartitionName=%s Nodes=%s Default=YES MaxTime=INFINITE State=UP" % (PARTITION, host),
        "",
    ])


def start_daemons(tmp):
    """munged, slurmctld and slurmd under ``tmp``; returns the environment that reaches them."""
    for d in ("state", "spool"):
        os.makedirs(os.path.join(tmp, d), exist_ok=True)
    munge_socket = os.path.join(tmp, "munge.socket")
    key = "/etc/munge/munge.key"
    if not os.path.exists(key):
        key = os.path.join(tmp, "munge.key")
        subprocess.run(["mungekey", "--create", "--keyfile", key], check=True)
        os.chmod(key, 0o600)
    subprocess.run(["munged", "--force", "--socket", munge_socket, "--pid-file", os.path.join(tmp, "munged.pid"),
                    "--key-file", key, "--seed-file", os.path.join(tmp, "munge.seed"),
                    "--log-file", os.path.join(tmp, "munged.log")], check=True)
    host = socket.gethostname().split(".")[0]
    memory_mb = int(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") / 2 ** 20 * 0.9)
    conf = os.path.join(tmp, "slurm.conf")
    with open(conf, "w") as fh:
        fh.write(slurm_conf(tmp, host, os.cpu_count(), memory_mb, munge_socket))
    env = dict(os.environ, SLURM_CONF=conf)
    if os.path.lexists(SYSTEM_CONF):
        raise SystemExit("test-slurm: %s exists: this test starts a SLURM of its own and must not shadow the"
                         " machine's; run it where no SLURM is configured" % SYSTEM_CONF)
    os.makedirs(os.path.dirname(SYSTEM_CONF), exist_ok=True)
    os.symlink(conf, SYSTEM_CONF)
    subprocess.run(["slurmctld", "-f", conf], check=True, env=env)
    subprocess.run(["slurmd", "-f", conf], check=True, env=env)
    for _ in range(60):
        out = subprocess.run(["sinfo", "-h", "-o", "%T"], env=env, capture_output=True, text=True).stdout.split()
        if out and all(s.startswith("idle") for s in out):
            log("one-node SLURM up (%s, %d CPUs), files in %s" % (host, os.cpu_count(), tmp))
            return env
        time.sleep(1)
    raise SystemExit("test-slurm: the node did not come up idle; see %s/slurmctld.log and slurmd.log" % tmp)


def stop_daemons(tmp):
    """Stop slurmd, slurmctld and munged by their pid files (the ones this run started); remove the
    link to the configuration if it is this run's."""
    for name in ("slurmd", "slurmctld", "munged"):
        pidfile = os.path.join(tmp, name + ".pid")
        if not os.path.exists(pidfile):
            continue
        try:
            pid = int(open(pidfile).read().split()[0])
            os.kill(pid, signal.SIGTERM)
            for _ in range(30):
                os.kill(pid, 0)
                time.sleep(0.5)
            os.kill(pid, signal.SIGKILL)
        except (ProcessLookupError, ValueError):
            pass
    if os.path.islink(SYSTEM_CONF) and os.readlink(SYSTEM_CONF) == os.path.join(tmp, "slurm.conf"):
        os.remove(SYSTEM_CONF)


def copy_workflow(dest):
    os.makedirs(dest)
    for item in WORKFLOW:
        src = os.path.join(REPO, item)
        if os.path.isdir(src):
            shutil.copytree(src, os.path.join(dest, item), ignore=shutil.ignore_patterns("__pycache__"))
        else:
            shutil.copy(src, dest)
    return dest


def snakemake(work, args, env, log_name):
    exe = os.path.join(os.path.dirname(sys.executable), "snakemake")
    t0 = time.time()
    with open(os.path.join(work, log_name), "w") as fh:
        res = subprocess.run([exe] + args, cwd=work, env=env, stdout=fh, stderr=subprocess.STDOUT)
    return res.returncode, time.time() - t0


def slurm_args(extra=()):
    return ["--profile", "profiles/slurm", "--config", "scale=smoke", "--jobs", "2",
            "--default-resources", "slurm_partition=%s" % PARTITION, "--slurm-no-account",
            "--slurm-status-command", "squeue",
            # a one-node cluster here answers at once: status every 5 s instead of the 40 s a busy one wants
            "--slurm-init-seconds-before-status-checks", "5"] + list(extra)


def read_rows(path):
    with open(path) as fh:
        return list(csv.reader(fh))


def kill_and_resume(work, env, reference):
    """Cancel the first simulate_case job after its first checkpoint; rerun; compare the history."""
    exe = os.path.join(os.path.dirname(sys.executable), "snakemake")
    fh = open(os.path.join(work, "slurm_kill.log"), "w")
    proc = subprocess.Popen([exe] + slurm_args(), cwd=work, env=env, stdout=fh, stderr=subprocess.STDOUT)
    killed = None
    try:
        for _ in range(3600):
            ck = glob.glob(os.path.join(work, "results", "smoke", "dem", "*", "seed1", "checkpoint.yade.gz"))
            if ck:
                case = ck[0].split(os.sep)[-3]
                # the executor's comment names the rule and its wildcards (case, seed)
                jobs = subprocess.run(["squeue", "-h", "-t", "running", "-o", "%i %k"], env=env, capture_output=True,
                                      text=True).stdout
                for line in jobs.splitlines():
                    job, _, comment = line.strip().partition(" ")
                    if comment.startswith("rule_simulate_case_wildcards_%s_" % case):
                        subprocess.run(["scancel", job], env=env, check=True)
                        killed = (case, job)
                        break
                if killed:
                    break
            if proc.poll() is not None:
                break
            time.sleep(1)
        proc.wait()
    finally:
        fh.close()
    if not killed:
        raise SystemExit("test-slurm: found no simulate_case job to cancel after a checkpoint")
    log("cancelled SLURM job %s (simulate_case %s) after its checkpoint; rerunning the workflow" % (killed[1], killed[0]))
    code, took = snakemake(work, slurm_args(), env, "slurm_resume.log")
    if code:
        raise SystemExit("test-slurm: the rerun after scancel failed (see %s/slurm_resume.log)" % work)
    run = os.path.join(work, "results", "smoke", "dem", killed[0], "seed1")
    resumed = read_rows(os.path.join(run, "history.csv"))
    whole = read_rows(os.path.join(reference, "results", "smoke", "dem", killed[0], "seed1", "history.csv"))
    ok = _same_history(resumed, whole)
    log("resumed %s: %d history rows, %s the uninterrupted run's (%.0f s)" % (
        killed[0], len(resumed) - 1, "equal to" if ok else "NOT equal to", took))
    return ok


def chain(local, env):
    """Case D's loading as a chain of one-minute SLURM jobs against the same loading uninterrupted."""
    smoke = os.path.join(local, "results", "smoke")
    args = ["--config", os.path.join(smoke, "config", "case_D.json"), "--case", "D", "--seed", "1",
            "--from-built", os.path.join(smoke, "dem", "D", "seed1", "built.yade.gz"),
            "--steps-file", os.path.join(smoke, "steps_per_cycle.json"), "--materials", os.path.join(smoke, "materials"),
            "--cycles", str(CHAIN_CYCLES), "--set", "dem.checkpoint_every_cycles=%d" % CHAIN_CHECKPOINT_EVERY]
    whole_dir, chain_dir = os.path.join(local, "chain_whole"), os.path.join(local, "chain_slurm")
    output = os.path.join(local, "chain_slurm.out")
    t0 = time.time()
    with open(os.path.join(local, "chain_whole.log"), "w") as fh:
        whole = subprocess.Popen(["yade", "-n", "-x", "-j1", "yade_scripts/load_case.py"] + args + ["--out", whole_dir],
                                 cwd=local, stdout=fh, stderr=subprocess.STDOUT)
    first = subprocess.run(["sbatch", "--parsable", "--time=1", "--cpus-per-task=1", "--partition=%s" % PARTITION,
                            "--job-name=gesc-chain", "--output=%s" % output, "profiles/slurm/chain_case.sh"] + args +
                           ["--out", chain_dir], cwd=local, env=env, capture_output=True, text=True, check=True).stdout.strip()
    log("chain: first job %s submitted (%d cycles, a checkpoint every %d, one-minute limit)" % (
        first, CHAIN_CYCLES, CHAIN_CHECKPOINT_EVERY))
    for _ in range(3600):
        queued = subprocess.run(["squeue", "-h", "-n", "gesc-chain", "-o", "%i"], env=env, capture_output=True,
                                text=True).stdout.split()
        if not queued and os.path.exists(output):
            break
        time.sleep(2)
    whole.wait()
    took = time.time() - t0
    text = open(output).read() if os.path.exists(output) else ""
    links = text.count("chain: link ")
    timeouts = text.count("ended TIMEOUT")
    resumed = text.count("resumed from the checkpoint after cycle")
    done = os.path.exists(os.path.join(chain_dir, "run.json"))
    if whole.returncode or not os.path.exists(os.path.join(whole_dir, "history.csv")):
        log("chain: the uninterrupted loading failed (see %s/chain_whole.log)" % local)
        return False
    same = done and _same_history(read_rows(os.path.join(chain_dir, "history.csv")),
                                  read_rows(os.path.join(whole_dir, "history.csv")))
    ok = done and same and links >= 2 and timeouts == links - 1 and resumed >= 1
    log("chain: %d jobs, %d of them stopped at their wall time and continued, %d resumed from a checkpoint;"
        " run %s; history %s the uninterrupted run's (%.0f s; the jobs' output in %s)" % (
            links, timeouts, resumed, "complete" if done else "NOT complete", "equal to" if same else "NOT equal to",
            took, output))
    return ok


def _same_history(a, b):
    """The same cycles, and each cycle's peak settlement within the suite's resume tolerance
    (tests/test_dem_smoke.py test_kill_and_resume_matches: a tenth of that cycle's increment plus
    0.001 mm; YADE rebuilds the contact order on load, so a resume is not bit-identical)."""
    if a[0] != b[0] or [r[0] for r in a[1:]] != [r[0] for r in b[1:]]:
        return False
    k = a[0].index("settlement_peak_mm")
    previous = 0.0
    for ra, rb in zip(a[1:], b[1:], strict=True):
        wa, wb = float(ra[k]), float(rb[k])
        if abs(wb - wa) > 0.1 * abs(wa - previous) + 1e-3:
            return False
        previous = wa
    return True


def profile_study(tmp, env, local):
    """The smoke study through profiles/slurm; its Tables 2 and 3 against the local run's."""
    work = copy_workflow(os.path.join(tmp, "slurm"))
    code, t_slurm = snakemake(work, slurm_args(), env, "slurm.log")
    if code:
        raise SystemExit("test-slurm: the smoke study through SLURM failed (see %s/slurm.log)" % work)
    jobs = sum(1 for line in open(os.path.join(work, "slurm.log")) if "Submitted job" in line or
               "submitted" in line.lower() and "slurm" in line.lower())
    log("smoke study through profiles/slurm: %.0f s (%d submission lines in the log)" % (t_slurm, jobs))
    ok = True
    for name in TABLES:
        same = read_rows(os.path.join(local, "results", "smoke", name)) == \
            read_rows(os.path.join(work, "results", "smoke", name))
        log("%s: %s" % (name, "equal to the digit" if same else "DIFFERENT"))
        ok = ok and same
    return ok


def main(argv=None):
    ap = argparse.ArgumentParser(prog="tests/slurm/slurm_check.py", description=__doc__.split("\n")[0])
    ap.add_argument("--keep", action="store_true", help="keep the temporary directory")
    ap.add_argument("--kill-and-resume", action="store_true", help="also cancel a running job and resume it")
    ap.add_argument("--chain", action="store_true",
                    help="also run one loading as a chain of one-minute jobs (profiles/slurm/chain_case.sh)")
    ap.add_argument("--only-chain", action="store_true",
                    help="the local smoke study and the chain only (not the study through profiles/slurm)")
    a = ap.parse_args(argv)
    tmp = tempfile.mkdtemp(prefix="gesc-slurm-")
    ok = False
    try:
        env = start_daemons(tmp)
        local = copy_workflow(os.path.join(tmp, "local"))
        code, t_local = snakemake(local, ["--profile", "profiles/default", "--cores", "2", "--config", "scale=smoke"],
                                  dict(os.environ), "local.log")
        if code:
            raise SystemExit("test-slurm: the local smoke study failed (see %s/local.log)" % local)
        log("local smoke study: %.0f s" % t_local)
        ok = True
        if not a.only_chain:
            ok = profile_study(tmp, env, local)
        if a.kill_and_resume:
            again = copy_workflow(os.path.join(tmp, "slurm_kill"))
            ok = kill_and_resume(again, env, local) and ok
        if a.chain or a.only_chain:
            ok = chain(local, env) and ok
    finally:
        stop_daemons(tmp)
        if a.keep or not ok:
            log("files kept in %s" % tmp)
        else:
            shutil.rmtree(tmp, ignore_errors=True)
    if not ok:
        raise SystemExit(1)
    log("passed")


if __name__ == "__main__":
    main()
