"""Shared by the tools: reading PETSc's -log_view output."""
import re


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
