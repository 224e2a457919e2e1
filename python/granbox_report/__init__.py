"""Read granbox run and sweep directories into plain Python tables.

The same reader ``granbox report`` uses, for your own scripts and notebooks. Standard library
only (``tomllib`` needs Python >= 3.11, Debian 12's python3; the p values of the report come
from Debian's scipy where it is installed, stats.py)::

    import sys; sys.path.insert(0, "/path/to/granbox/python")
    from granbox_report import load_run, load_sweep

    run = load_run("runs/small")            # one run directory
    run.status                              # "completed", "failed", "interrupted", "corrupt", ...
    run.reason                              # why it has no values ("failed: runaway: ...")
    run.summary["drag_mean_over_intruders_N"]
    drag = run.intruders()                  # intruders.csv as a Table
    drag.column("drag_N", id=0)             # one intruder's drag time series

    sweep = load_sweep("runs/duo_velocity_dy")
    for case in sweep.cases:                # in the order of the series
        print(case.name, case.values, case.run.status)
    rows = sweep.table()                    # one dict per case: the report's table
    both = load_sweeps(["runs/thrust_I", "runs/thrust_II"])  # one table, "series/case" names

A ``Table`` holds the columns of a CSV file (``table.columns``: name -> list of floats).
Reference: docs/sweep.md, "Reading runs from Python".

The modules, each building only on those before it (no import circle; held by
tests/python/test_package.py): files (the bounded reader), values, stats, quantities,
motion, row (the report's row of one case), model (Table, Run, Case, Sweep), load (the
reader), table (the report's tables), plots, report.
"""

from .files import BoundedReadError
from .load import SweepFormatError, load_run, load_sweep, load_sweeps, read_csv
from .model import Case, Run, Sweep, Table

__all__ = ["BoundedReadError", "Case", "Run", "Sweep", "SweepFormatError", "Table", "load_run",
           "load_sweep", "load_sweeps", "read_csv"]
