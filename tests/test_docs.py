"""The docs match the tree: the layout table (``docs/layout.md``) names every source file of the
Rust crates and the Python package and only existing ones; the README is one page and its
links and commands point at files that exist."""

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _layout_rows() -> dict[str, set[str]]:
    text = (ROOT / "docs" / "layout.md").read_text()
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
        ("training/", ROOT / "training", ".py"),
    ):
        named = {part.removesuffix(".py") for n in rows[row] for part in n.split("/") if part}
        named = {n for n in named if re.fullmatch(r"[a-z_][a-z0-9_]*", n)}
        tree = _names(folder, suffix)
        assert tree - named == set(), f"{row}: files the layout table does not name"
        assert named - tree - {"src", "littledog"} == set(), f"{row}: names not in the tree"


def test_readme_is_one_page_whose_links_exist():
    text = (ROOT / "README.md").read_text()
    assert len(text.splitlines()) <= 250
    links = re.findall(r"\]\(([^)#]+)(?:#[^)]*)?\)", text)
    paths = [p for p in links if not p.startswith("http")]
    assert paths, "the README links its docs"
    for p in paths:
        assert (ROOT / p).exists(), p
    for script in re.findall(r"training/[a-z_]+\.py", text):
        assert (ROOT / script).is_file(), script


def test_no_api_doc_cites_the_notebook():
    """The notebook is history: source files cite the design docs, not it."""
    for folder in ("rust", "python", "training"):
        for path in (ROOT / folder).rglob("*"):
            if path.suffix in (".rs", ".py") and "target" not in path.parts:
                text = path.read_text()
                assert "timed-swing-training" not in text and "notebook/" not in text, path


def test_readme_python_example_runs():
    """The README's Python block, as a newcomer would paste it."""
    text = (ROOT / "README.md").read_text()
    block = text.split("```python", 1)[1].split("```", 1)[0]
    exec(compile(block, "README.md", "exec"), {})  # noqa: S102
