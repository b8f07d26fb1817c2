"""Shared by the tools: running mpswedge under mpirun, reading PETSc's -log_view output, the reference values."""
import functools
import os
import re
import statistics
import subprocess
import sys

# The paper's Table 1 MPS values (gravity on) and the exact similarity values (gravity off),
# by deadrise: docs/references.md.
PAPER_MPS = {30: 15.40, 45: 4.17, 60: 1.17}
EXACT = {30: 13.99, 45: 3.447, 60: 0.805}


def paper_dt(dp):
    """The time step at spacing dp with the paper's Courant number: 0.0002 s at 0.005 m."""
    return 0.0002 * dp / 0.005


# Open MPI refuses root without these (containers, CI).
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")


def mpirun(ranks, oversubscribe=None):
    """The mpirun prefix for `ranks` ranks; oversubscribes when there are more ranks than cores."""
    if oversubscribe is None:
        oversubscribe = ranks > os.cpu_count()
    return ["mpirun", "-n", str(ranks)] + (["--oversubscribe"] if oversubscribe else [])


def run_or_exit(cmd, tail=2000):
    """Runs a command; on failure exits naming it, with its error message and the end of its output.

    The whole output is also kept in run.log in the command's -output_dir (when it has one), so
    that a long run that fails keeps the cause: PETSc prints it first, then the options.
    """
    if "-output_dir" in cmd and "-overwrite" not in cmd:
        cmd = cmd + ["-overwrite"]  # the tools own their run folders: a rerun with other options replaces a run
    r = subprocess.run(cmd, env=ENV, capture_output=True, text=True)
    if "-output_dir" in cmd:
        out = cmd[cmd.index("-output_dir") + 1]
        if os.path.isdir(out):
            with open(os.path.join(out, "run.log"), "w") as f:
                f.write(r.stdout + r.stderr)
    if r.returncode:
        cause = [l for l in r.stderr.splitlines() if "PETSC ERROR" in l][:8]
        sys.exit(f"failed: {' '.join(cmd)}\n" + "\n".join(cause) + f"\n...\n{r.stdout[-tail:]}{r.stderr[-tail:]}")
    return r


def stage_times(path):
    """Seconds per log stage from -log_view's 'Summary of Stages' table (max over ranks)."""
    times, in_table = {}, False
    for line in open(path):
        if line.startswith("Summary of Stages"):
            in_table = True
            continue
        if in_table:
            m = re.match(r"\s*\d+:\s+(.+?):\s+([0-9.eE+-]+)\s", line)
            if m:
                times[m.group(1).strip()] = float(m.group(2))
            elif times and not line.strip():
                break
    return times


def stretch_means(rows, edges, column):
    """Time means of a force.csv column (rows: dicts with "t") over [edges[k], edges[k+1]),
    the last stretch including its end."""
    out = []
    for a, b in zip(edges[:-1], edges[1:]):
        vals = [r[column] for r in rows if a <= r["t"] < b or (b == edges[-1] and r["t"] == b)]
        out.append(statistics.fmean(vals) if vals else float("nan"))
    return out


@functools.lru_cache(maxsize=None)
def default_scheme(exe):
    """The binary's own default -scheme, as its -help prints it (`-scheme <now S : ...>`)."""
    r = subprocess.run([exe, "-help"], capture_output=True, text=True, env=ENV)
    m = re.search(r"^\s*-scheme <now (\w+)", r.stdout + r.stderr, re.M)
    if not m:
        sys.exit(f"{exe} -help does not show -scheme's default")
    return m.group(1)
