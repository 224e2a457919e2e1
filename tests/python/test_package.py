"""The layout of granbox_report: its modules import one another without a circle (every import
counts: at the top, inside a function, under TYPE_CHECKING), the low modules build on nothing
above them, and every name that callers import keeps its place (no runs needed)."""

import ast
import shutil
import tempfile
import unittest
from pathlib import Path

import granbox_report

PACKAGE = Path(granbox_report.__file__).resolve().parent

# Modules that import nothing of the package (every other module may build on them).
LEAVES = {"files", "values", "stats", "quantities"}
# What a module must never import: the model and what it builds on never the reader, the
# tables, the plots or the report; the tables never the reader.
NEVER = {
    "motion": {"row", "model", "load", "table", "plots", "report", "__init__"},
    "row": {"model", "load", "table", "plots", "report", "__init__"},
    "model": {"load", "table", "plots", "report", "__init__"},
    "load": {"table", "plots", "report", "__init__"},
    "table": {"load", "plots", "report", "__init__"},
}


def import_graph(package: Path) -> dict[str, set[str]]:
    """Module -> the modules of the package it imports, from the source of every module
    (ast, so every import statement counts wherever it stands). ``from . import x`` names the
    module x where there is one, else the package's __init__; so does ``from granbox_report
    import x``."""
    modules = {p.stem for p in package.glob("*.py")}
    graph: dict[str, set[str]] = {}
    for path in sorted(package.glob("*.py")):
        edges: set[str] = set()
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            targets: list[str] = []
            if isinstance(node, ast.ImportFrom):
                relative = node.level > 0
                absolute = (node.module or "").split(".")[0] == package.name and not relative
                if relative and node.level > 1:
                    continue  # above the package
                if relative or absolute:
                    parts = (node.module or "").split(".")[0 if relative else 1:]
                    head = parts[0] if parts and parts[0] else ""
                    if head:
                        targets.append(head)
                    else:  # from . import x, from granbox_report import x
                        targets += [a.name if a.name in modules else "__init__"
                                    for a in node.names]
            elif isinstance(node, ast.Import):
                for a in node.names:
                    parts = a.name.split(".")
                    if parts[0] == package.name:
                        targets.append(parts[1] if len(parts) > 1 else "__init__")
            edges |= {t for t in targets if t in modules}
        edges.discard(path.stem)
        graph[path.stem] = edges
    return graph


def find_cycle(graph: dict[str, set[str]]) -> list[str]:
    """A circle of imports (["load", "table", "load"]), or [] where there is none."""
    state: dict[str, int] = {}  # 1: on the current path, 2: done
    path: list[str] = []

    def visit(node: str) -> list[str]:
        state[node] = 1
        path.append(node)
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == 1:
                return path[path.index(nxt):] + [nxt]
            if nxt not in state:
                found = visit(nxt)
                if found:
                    return found
        path.pop()
        state[node] = 2
        return []

    for node in sorted(graph):
        if node not in state:
            found = visit(node)
            if found:
                return found
    return []


class ImportGraphTest(unittest.TestCase):
    def test_the_modules_import_one_another_without_a_circle(self):
        graph = import_graph(PACKAGE)
        self.assertIn("model", graph)
        cycle = find_cycle(graph)
        self.assertEqual(cycle, [], "import circle: " + " -> ".join(cycle))

    def test_the_layers(self):
        graph = import_graph(PACKAGE)
        for module in LEAVES:
            self.assertEqual(graph[module], set(), f"{module} imports {graph[module]}")
        for module, never in NEVER.items():
            self.assertEqual(graph[module] & never, set(), f"{module} imports "
                             f"{sorted(graph[module] & never)}")
        # What the graph is read from: the reader builds on the model, the tables on the
        # model and stats, the model on row, the report on the reader and the tables.
        self.assertLessEqual({"model", "files", "values"}, graph["load"])
        self.assertLessEqual({"model", "row", "stats"}, graph["table"])
        self.assertLessEqual({"files", "row", "values"}, graph["model"])
        self.assertLessEqual({"load", "table", "plots"}, graph["report"])

    def test_a_circle_anywhere_is_found(self):
        self.assertEqual(find_cycle({"load": {"table"}, "table": {"load"}}),
                         ["load", "table", "load"])
        self.assertEqual(find_cycle({"a": {"b"}, "b": {"c"}, "c": set()}), [])
        edits = {
            # The circle this layout removed: the reader importing the row of a case from the
            # tables, and the tables importing load.Case for its type only.
            "load and table": {"load.py": "from .table import case_row\n",
                               "table.py": "from typing import TYPE_CHECKING\n\n"
                                           "if TYPE_CHECKING:\n    from .load import Case\n"},
            # The row of a case annotated with the model's Case (the model builds on row).
            "model and row": {"row.py": "from typing import TYPE_CHECKING\n\n"
                                        "if TYPE_CHECKING:\n    from .model import Case\n"},
            # An import inside a function: the model reaching up to the tables.
            "model and table": {"model.py": "def rows(sweep):\n"
                                            "    from .table import drag_windows\n"
                                            "    return drag_windows(sweep.cases, [0, 1])\n"},
        }
        for what, files in edits.items():
            with tempfile.TemporaryDirectory() as tmp:
                copy = Path(tmp) / PACKAGE.name
                shutil.copytree(PACKAGE, copy, ignore=shutil.ignore_patterns("__pycache__"))
                self.assertEqual(find_cycle(import_graph(copy)), [])
                for name, text in files.items():
                    (copy / name).write_text((copy / name).read_text() + "\n\n" + text)
                cycle = find_cycle(import_graph(copy))
                self.assertEqual(sorted(set(cycle)), sorted(what.split(" and ")), what)
                self.assertEqual(cycle[0], cycle[-1], what)


class PublicNamesTest(unittest.TestCase):
    """Callers keep importing what they imported before the model was split from the reader
    and the statistics from the tables."""

    def test_the_package_exports(self):
        for name in granbox_report.__all__:
            self.assertTrue(hasattr(granbox_report, name), name)
        from granbox_report import (BoundedReadError, Case, Run, Sweep,  # noqa: F401
                                    SweepFormatError, Table, load_run, load_sweep, load_sweeps,
                                    read_csv)

    def test_the_names_of_the_reader_and_the_tables_stay(self):
        from granbox_report import load, model, row, stats, table
        for name in ("Table", "Run", "Case", "Sweep", "UnknownCaseError"):
            self.assertIs(getattr(load, name), getattr(model, name), name)
        for name in ("case_row", "transverse_pair", "TRANSVERSE_PAIR", "MEASURED_COLUMNS"):
            self.assertIs(getattr(table, name), getattr(row, name), name)
        for name in ("mean_sd", "betainc", "f_survival"):
            self.assertIs(getattr(table, name), getattr(stats, name), name)
        for name in ("SweepFormatError", "check_manifest", "load_run", "load_sweep",
                     "load_sweeps", "read_csv", "read_scene", "read_json_file"):
            self.assertTrue(callable(getattr(load, name)), name)
        for name in ("engine_pairs", "seed_spread", "over_seeds", "series_variation",
                     "drag_windows", "window_drag", "parse_windows", "write_csv",
                     "markdown_table"):
            self.assertTrue(callable(getattr(table, name)), name)


if __name__ == "__main__":
    unittest.main()
