"""The README's layout table matches the tree: every module it names exists, and every source
file of the Rust crates and the Python package is named in its row."""

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _layout_rows() -> dict[str, set[str]]:
    text = (ROOT / "README.md").read_text()
    section = text.split("## Layout", 1)[1].split("\n## ", 1)[0]
    rows = {}
    for line in section.splitlines():
        m = re.match(r"^\| `([^`]+)` \| (.*) \|$", line)
        if m:
            rows[m.group(1)] = set(re.findall(r"`([^`]+)`", m.group(2)))
    return rows


def _names(folder: Path, suffix: str) -> set[str]:
    """Stems of the source files below ``folder`` (entry points excluded), and the folders."""
    skip = {"mod", "lib", "__init__"}
    files = {p.stem for p in folder.rglob(f"*{suffix}") if p.stem not in skip}
    folders = {p.name for p in folder.rglob("*") if p.is_dir() and p.name != "__pycache__"}
    return files | folders


def test_readme_layout_names_every_source_file_and_only_existing_ones():
    rows = _layout_rows()
    for row, folder, suffix in (
        ("rust/littledog/", ROOT / "rust/littledog/src", ".rs"),
        ("rust/littledog-py/", ROOT / "rust/littledog-py/src", ".rs"),
        ("python/littledog/", ROOT / "python/littledog", ".py"),
    ):
        named = {part.removesuffix(".py") for n in rows[row] for part in n.split("/") if part}
        named = {n for n in named if re.fullmatch(r"[a-z_][a-z0-9_]*", n)}
        tree = _names(folder, suffix)
        assert tree - named == set(), f"{row}: files the layout table does not name"
        assert named - tree - {"src", "littledog"} == set(), f"{row}: names not in the tree"
