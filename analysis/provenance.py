"""Where a committed record comes from: the commit, the UTC date and the machine."""
import datetime
import os
import platform
import subprocess


def provenance():
    """The commit (with '+changes' when the tree differs from it), the UTC date and the machine of a record."""
    def git(*a):
        try:
            return subprocess.run(("git",) + a, capture_output=True, text=True, check=True).stdout.strip()
        except (OSError, subprocess.CalledProcessError):
            return ""
    commit = git("rev-parse", "--short", "HEAD") or "unknown"
    if git("status", "--porcelain", "--untracked-files=no"):
        commit += "+changes"
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as fh:
            cpu = next(line.split(":", 1)[1].strip() for line in fh if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    return {"commit": commit, "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d"),
            "machine": "%s, %d cores, %s" % (cpu, os.cpu_count() or 0, platform.platform())}
