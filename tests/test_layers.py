"""The layering rules of docs/architecture.md, read off the source: which layer imports which,
and that no module outside designs/ names a robot."""

import ast
from pathlib import Path

import pytest

from legopt.designs import ROBOTS

SRC = Path(__file__).parent.parent / "src" / "legopt"

# layer → the legopt layers it may import (besides itself); errors, files, progress and the package root are leaves
LEAVES = {"errors", "files", "progress", "__init__"}
ALLOWED = {
    "errors": set(),
    "files": set(),
    "progress": set(),
    "metrics": {"model", "errors"},
    "model": {"errors"},
    "control": {"model", "errors"},
    "designs": {"model", "errors", "files"},
    "sim": {"model", "control", "designs", "metrics", "errors", "files"},
    "export": {"model", "designs", "sim", "errors"},
    "optimize": {"model", "control", "designs", "sim", "metrics", "export", "validate"} | LEAVES,
    "validate": {"model", "control", "designs", "sim", "metrics", "export"} | LEAVES,
    "report": {"model", "control", "designs", "sim", "metrics", "export", "optimize", "validate"} | LEAVES,
    "cli": {"model", "control", "designs", "sim", "metrics", "export", "optimize", "validate", "report"} | LEAVES,
}


def _layer(path: Path) -> str:
    rel = path.relative_to(SRC)
    return rel.parts[0] if len(rel.parts) > 1 else rel.stem


def _imports(path: Path):
    """(line, absolute module) of every legopt import in the file, relative ones resolved."""
    package = ["legopt", *path.relative_to(SRC).parent.parts]
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[: len(package) - node.level + 1]
                names = [".".join(base + ([node.module] if node.module else []))]
                if not node.module:  # from . import x, y
                    names = [".".join(base + [a.name]) for a in node.names]
            else:
                names = [node.module]
        elif isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        else:
            continue
        for name in names:
            if name == "legopt" or name.startswith("legopt."):
                yield node.lineno, name


MODULES = sorted(SRC.rglob("*.py"))


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(SRC)))
def test_imports_follow_the_layers(path):
    layer = _layer(path)
    for line, name in _imports(path):
        parts = name.split(".")
        target = parts[1] if len(parts) > 1 and parts[1] in ALLOWED else "__init__"  # legopt.__version__: the root
        if target == layer:
            continue
        assert target in ALLOWED[layer], f"{path.relative_to(SRC)}:{line}: {layer}/ imports {name}"
        if layer != "designs" and target == "designs":  # the registry and the Robot type, never a robot's module
            assert len(parts) <= 3 and (len(parts) == 2 or parts[2] == "base"), \
                f"{path.relative_to(SRC)}:{line}: imports a robot's module {name}"


def _strings(tree):
    """String constants that are not docstrings."""
    docs = {id(n.body[0].value) for n in ast.walk(tree)
            if isinstance(n, (ast.Module, ast.FunctionDef, ast.ClassDef, ast.AsyncFunctionDef))
            and n.body and isinstance(n.body[0], ast.Expr) and isinstance(n.body[0].value, ast.Constant)}
    return [n for n in ast.walk(tree) if isinstance(n, ast.Constant) and isinstance(n.value, str) and id(n) not in docs]


@pytest.mark.parametrize("path", [p for p in MODULES if _layer(p) != "designs"], ids=lambda p: str(p.relative_to(SRC)))
def test_no_module_outside_designs_names_a_robot(path):
    for node in _strings(ast.parse(path.read_text())):
        for name in ROBOTS:
            assert name not in node.value, f"{path.relative_to(SRC)}:{node.lineno} names robot {name!r}"


def _module(path: Path) -> str:
    rel = path.relative_to(SRC).with_suffix("")
    parts = ["legopt", *rel.parts]
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _graph() -> dict[str, set[str]]:
    """Module → the legopt modules it imports anywhere in it (function-level imports included), each
    import resolved to the deepest module that exists (`from .x import f` is module x, `from . import y`
    module y)."""
    names = {_module(p) for p in MODULES}
    graph = {}
    for path in MODULES:
        me = _module(path)
        out = set()
        for _, name in _imports(path):
            while name not in names and "." in name:
                name = name.rpartition(".")[0]
            if name != me and name in names:
                out.add(name)
        graph[me] = out
    return graph


def test_the_import_graph_has_no_cycle():
    """No two modules import each other, directly or around a circle, not even from inside a function
    (issue 29: sim/control.py and sim/tasks.py did, one import hidden in a function). A package's
    __init__ importing its own modules is not a cycle of ideas, so a package's own children are left out
    of its edges."""
    graph = _graph()
    for me, out in graph.items():
        graph[me] = {m for m in out if not m.startswith(me + ".")}
    state, stack = {}, []

    def visit(m):
        state[m] = "open"
        stack.append(m)
        for n in sorted(graph[m]):
            if state.get(n) == "open":
                cycle = stack[stack.index(n):] + [n]
                pytest.fail("import cycle: " + " → ".join(cycle))
            if n not in state:
                visit(n)
        stack.pop()
        state[m] = "done"

    for m in sorted(graph):
        if m not in state:
            visit(m)


@pytest.mark.parametrize("path", [p for p in MODULES if _layer(p) in ("control", "sim", "optimize")],
                         ids=lambda p: str(p.relative_to(SRC)))
def test_no_long_argument_lists(path):
    """No function of control/, sim/ or optimize/ takes more than 6 parameters besides the Problem
    (issue 29: what a run shares travels as the Problem, a control step's as its Controller)."""
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)):
            a = node.args
            names = [x.arg for x in a.posonlyargs + a.args + a.kwonlyargs if x.arg not in ("self", "cls", "problem")]
            assert len(names) <= 6, f"{path.relative_to(SRC)}:{node.lineno} takes {len(names)}: {', '.join(names)}"
