"""The source tree's shape: no import circles between sibling modules (Rust) or between the
training scripts (Python), no function in the environment over 60 lines and none in the core
over 100, and no source file over 800 lines."""

import ast
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CORE = ROOT / "rust" / "littledog" / "src"


def _cycles(edges: set[tuple[str, str]]) -> set[tuple[str, ...]]:
    """The nodes of every cycle of the directed graph ``edges``, each as a sorted tuple."""
    graph: dict[str, set[str]] = {}
    for a, b in edges:
        graph.setdefault(a, set()).add(b)
    found = set()

    def walk(node, path):
        for nxt in graph.get(node, ()):
            if nxt in path:
                found.add(tuple(sorted(set(path[path.index(nxt) :]))))
            elif len(path) < 20:
                walk(nxt, [*path, nxt])

    for node in graph:
        walk(node, [node])
    return found


def _rust_module(path: Path) -> list[str]:
    parts = list(path.relative_to(CORE).with_suffix("").parts)
    return parts[:-1] if parts[-1] in ("mod", "lib") else parts


def _rust_edges() -> set[tuple[str, str]]:
    """(module, module) for every `crate::` or `super::` path in the core's code (tests and
    comments left out), between siblings: the first modules where the two paths differ."""
    edges = set()
    for path in CORE.rglob("*.rs"):
        if "bin" in path.parts:
            continue
        me = _rust_module(path)
        code = path.read_text().split("#[cfg(test)]")[0]
        for line in code.splitlines():
            if line.strip().startswith("//"):
                continue
            for m in re.finditer(r"\b(crate|super)((?:::\w+)+)", line):
                rest = [p for p in m.group(2).split("::") if p]
                target = rest if m.group(1) == "crate" else me[:-1] + rest
                module = []
                for part in target:
                    candidate = CORE.joinpath(*module, part)
                    if not (
                        candidate.with_suffix(".rs").exists() or (candidate / "mod.rs").exists()
                    ):
                        break
                    module.append(part)
                k = 0
                while k < min(len(me), len(module)) and me[k] == module[k]:
                    k += 1
                if k < len(me) and k < len(module):
                    edges.add(("::".join(me[: k + 1]), "::".join(module[: k + 1])))
    return edges


def test_no_import_circles_between_the_cores_modules():
    edges = _rust_edges()
    assert ("sim::world", "sim::state") in edges  # the checker sees real edges
    assert _cycles(edges) == set()


def test_the_checker_finds_a_circle():
    assert _cycles({("a", "b"), ("b", "c"), ("c", "a"), ("c", "d")}) == {("a", "b", "c")}


def _python_edges(folder: Path) -> set[tuple[str, str]]:
    """(script, sibling) for every import of a sibling in the training scripts, at module level
    or inside a function; ``research.X`` counts as ``research/X``."""
    scripts = {p.relative_to(folder).with_suffix("").as_posix(): p for p in folder.rglob("*.py")}
    edges = set()
    for name, path in scripts.items():
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.module:
                targets = [node.module] + [f"{node.module}.{a.name}" for a in node.names]
            else:
                continue
            for t in targets:
                sibling = t.replace(".", "/")
                if sibling in scripts and sibling != name:
                    edges.add((name, sibling))
    return edges


def test_no_import_circles_between_the_training_scripts():
    edges = _python_edges(ROOT / "training")
    assert ("evaluate", "episodes") in edges
    assert _cycles(edges) == set()


def test_the_users_entry_points_do_not_import_the_research_tools_but_its_analyses():
    edges = _python_edges(ROOT / "training")
    for entry in ("train", "compare", "progress", "rllib_train", "episodes", "gait_metrics"):
        assert not any(a == entry and b.startswith("research/") for a, b in edges), entry
    research = {b for a, b in edges if a == "evaluate" and b.startswith("research/")}
    assert research == {"research/analyses"}


def _rust_functions(path: Path):
    """(name, first line, length in lines) of each function with a body in ``path``."""
    lines = path.read_text().splitlines()
    for i, line in enumerate(lines):
        m = re.match(r"\s*(?:pub(?:\([^)]*\))?\s+)?(?:const\s+)?fn\s+(\w+)", line)
        if not m:
            continue
        depth, started = 0, False
        for j in range(i, len(lines)):
            depth += lines[j].count("{") - lines[j].count("}")
            started = started or "{" in lines[j]
            if not started and lines[j].rstrip().endswith(";"):
                break
            if started and depth == 0:
                yield m.group(1), i + 1, j - i + 1
                break


def test_no_function_in_env_over_60_lines_and_none_in_the_core_over_100():
    long = []
    for path in CORE.rglob("*.rs"):
        limit = 60 if "env" in path.relative_to(CORE).parts[:1] else 100
        for name, line, n in _rust_functions(path):
            if n > limit:
                long.append(f"{path.relative_to(ROOT)}:{line} {name}: {n} lines (at most {limit})")
    assert long == []


def test_no_source_file_over_800_lines():
    folders = [ROOT / "rust", ROOT / "python", ROOT / "training"]
    big = [
        f"{p.relative_to(ROOT)}: {n}"
        for folder in folders
        for p in folder.rglob("*")
        if p.suffix in (".rs", ".py") and "target" not in p.parts
        for n in [len(p.read_text().splitlines())]
        if n > 800
    ]
    assert big == []
