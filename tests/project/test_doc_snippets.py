"""The documentation runs as written: every ```python block (and every ``>>>`` session) of
README.md and docs/**/*.md is executed, and the pages hold together.

Each page runs in a fresh namespace, its blocks in order (a later block may use what an
earlier one defined), in a temporary folder that sees the repository's ``scenes/``,
``tests/`` and ``docs/`` through links, so the snippets find the files they name and
write their ``out/...`` files where they litter nothing. Blocks that are not Python to run
say what they are (```bash, ```text, ```toml, ...): a block without a language fails the
check below rather than being skipped.
"""

from __future__ import annotations

import doctest
import re
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest

import pyshade
from pyshade.errors import BackendError
from pyshade.gpu.context import get_context

from ..conftest import REQUIRED, ROOT

PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").rglob("*.md"))]
RUNNABLE = {"python", "pycon"}
NOT_RUN = {"bash", "sh", "text", "toml", "glsl", "json", "jsonl", "ini", "diff"}
FENCE = re.compile(r"^(?P<indent>[ \t]*)```(?P<lang>[^\n`]*)\n(?P<body>.*?)^(?P=indent)```[ \t]*$",
                   re.MULTILINE | re.DOTALL)
# What the repository's text must not point at: places outside it and its tracker.
OUTSIDE = re.compile(r"\.\./shared|the\s+seed\b|DESIGN\.md|\bissues?\s+#?\d+", re.IGNORECASE)
TEXT_SUFFIXES = {".md", ".py", ".glsl", ".vert", ".frag", ".geom", ".toml", ".sh", ".txt"}
# Pages whose text promises runnable cells keep at least this many (a page that lost its
# examples would otherwise pass by running nothing).
MIN_PYTHON_BLOCKS = {"README.md": 1, "docs/notebooks.md": 4, "docs/output-encoding.md": 1,
                     "docs/compatibility.md": 1, "docs/viewer.md": 1, "docs/lighting.md": 1,
                     "docs/testing-plugin.md": 4}
LINK = re.compile(r"!?\[[^\]]*\]\((?P<target>[^)\s]+)\)")


@dataclass(frozen=True)
class Block:
    """One fenced block of a page: its language, its text (indent removed), its line."""

    page: Path
    line: int
    language: str
    text: str

    @property
    def where(self) -> str:
        return f"{self.page.relative_to(ROOT)}:{self.line}"


def blocks(page: Path) -> list[Block]:
    """Every fenced block of ``page``, in order."""
    text = page.read_text()
    found = []
    for match in FENCE.finditer(text):
        indent = len(match["indent"])
        body = "".join(line[indent:] for line in match["body"].splitlines(keepends=True))
        found.append(Block(page, text.count("\n", 0, match.start()) + 1,
                           match["lang"].strip(), body))
    return found


def python_blocks(page: Path) -> list[Block]:
    return [block for block in blocks(page) if block.language in RUNNABLE]


def run_block(block: Block, namespace: dict[str, object]) -> None:
    """Execute one block in ``namespace``: a ``>>>`` session as a doctest, else as code."""
    if block.language == "pycon" or block.text.lstrip().startswith(">>>"):
        test = doctest.DocTestParser().get_doctest(block.text, namespace, block.where,
                                                   str(block.page), block.line)
        runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
        runner.run(test, clear_globs=False)
        assert runner.failures == 0, f"{block.where}: {runner.failures} example(s) failed"
        return
    # Line numbers in a traceback are the page's own.
    code = compile("\n" * block.line + block.text, block.where, "exec")
    exec(code, namespace)


@pytest.fixture(scope="module")
def gl_available() -> None:
    """The snippets render with the default backend; it must start (or be skipped)."""
    try:
        get_context("auto")
    except BackendError as exc:
        if REQUIRED:
            pytest.fail(f"no backend starts for the documentation's snippets: {exc}")
        pytest.skip(f"no backend: {exc}")


@pytest.fixture
def sandbox(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """A working folder that sees the repository's files and keeps what snippets write."""
    for name in ("scenes", "tests", "docs"):
        (tmp_path / name).symlink_to(ROOT / name)
    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("PYSHADE_BACKEND", raising=False)
    return tmp_path


@pytest.mark.parametrize("page", [p for p in PAGES if python_blocks(p)],
                         ids=lambda p: str(p.relative_to(ROOT)))
def test_every_python_snippet_runs(page: Path, gl_available: None, sandbox: Path) -> None:
    namespace: dict[str, object] = {"__name__": f"doc_{page.stem.replace('-', '_')}"}
    for block in python_blocks(page):
        run_block(block, namespace)
    # Nothing a snippet wrote went through the links into the repository.
    for name in ("scenes", "tests", "docs"):
        assert (sandbox / name).is_symlink()


def test_snippets_reach_only_the_submodules_import_pyshade_gives() -> None:
    # Run in the suite's process, a snippet could use a submodule some other test imported;
    # a user's fresh interpreter has only what `import pyshade` loads (and the lazy ones).
    fresh = subprocess.run(
        [sys.executable, "-c", "import sys, pyshade; print(*sorted({m.split('.')[1] for m in "
         "sys.modules if m.startswith('pyshade.')}))"],
        capture_output=True, text=True, check=True, cwd=ROOT).stdout.split()
    reachable = {*fresh, *pyshade.LAZY_SUBMODULES}
    package = ROOT / "pyshade"
    submodules = {p.stem for p in package.glob("*.py")} | {
        p.name for p in package.iterdir() if (p / "__init__.py").exists()}
    unreachable = []
    for page in PAGES:
        imported: set[str] = set()
        for block in python_blocks(page):
            imported |= set(re.findall(r"(?:from|import)\s+pyshade\.(\w+)", block.text))
            for names in re.findall(r"from\s+pyshade\s+import\s+\(?([\w\s,]+)", block.text):
                imported |= {name.strip() for name in names.split(",")}
            unreachable += [f"{block.where}: pyshade.{name}" for name in
                            re.findall(r"\bpyshade\.(\w+)\.", block.text)
                            if name in submodules and name not in reachable | imported]
    assert not unreachable, f"used without an import that loads them: {unreachable}"


def test_pages_keep_their_examples() -> None:
    counts = {name: len(python_blocks(ROOT / name)) for name in MIN_PYTHON_BLOCKS}
    assert all(counts[name] >= least for name, least in MIN_PYTHON_BLOCKS.items()), counts


def test_every_block_names_its_language() -> None:
    unnamed = [f"{b.where}: ```{b.language}" for page in PAGES for b in blocks(page)
               if b.language not in RUNNABLE | NOT_RUN]
    assert not unnamed, ("fenced blocks need a language: python (run by this test) or one of "
                         f"{sorted(NOT_RUN)} (not run): {unnamed}")


# The plugin page's complete test files, in the order it shows them (a general one, then
# matrices, textures and property-based inputs).
PLUGIN_EXAMPLES = ("test_plugin_example.py", "test_plugin_matrix_example.py",
                   "test_plugin_texture_example.py", "test_plugin_property_example.py")


def test_the_plugin_page_shows_the_plugin_example_as_it_is() -> None:
    # tests/compare/test_plugin_*example.py run through pytest's plugin fixtures; the page
    # must show exactly those files, so what users copy is what the suite runs.
    shown = python_blocks(ROOT / "docs" / "testing-plugin.md")
    assert [b.text for b in shown] == [(ROOT / "tests/compare" / name).read_text()
                                       for name in PLUGIN_EXAMPLES]


def test_readme_is_short_and_links_every_page() -> None:
    readme = (ROOT / "README.md").read_text()
    assert len(readme.splitlines()) <= 250
    linked = {m["target"].split("#")[0] for m in LINK.finditer(readme)}
    missing = [p.name for p in sorted((ROOT / "docs").glob("*.md"))
               if f"docs/{p.name}" not in linked]
    assert not missing, f"README.md does not link {missing}"


def test_readme_command_table_names_every_subcommand() -> None:
    usage = subprocess.run([sys.executable, "-m", "pyshade", "--help"], capture_output=True,
                           text=True, check=True).stdout
    subcommands = re.search(r"\{([a-z,-]+)\}", usage)  # names may have hyphens: export-web
    assert subcommands, usage
    readme = (ROOT / "README.md").read_text()
    missing = [name for name in subcommands[1].split(",") if f"`pyshade {name}" not in readme]
    assert not missing and "`pyshade --version`" in readme, f"README lacks pyshade {missing}"


def _anchors(page: Path) -> set[str]:
    """The anchors GitHub gives a page's headings (lower case, punctuation dropped)."""
    text = FENCE.sub("", page.read_text())
    seen: dict[str, int] = {}
    anchors = set()
    for heading in re.findall(r"^#{1,6} (.+?)\s*$", text, re.MULTILINE):
        slug = re.sub(r"[^\w\- ]", "", heading.lower()).replace(" ", "-")
        count = seen.get(slug, 0)
        seen[slug] = count + 1
        anchors.add(slug if count == 0 else f"{slug}-{count}")
    return anchors


def test_links_and_images_point_at_what_exists() -> None:
    broken = []
    for page in PAGES:
        for match in LINK.finditer(FENCE.sub("", page.read_text())):
            target = match["target"]
            if re.match(r"[a-z]+:", target):
                continue  # a web address
            path, _, anchor = target.partition("#")
            file = page if not path else (page.parent / path)
            if not file.exists():
                broken.append(f"{page.relative_to(ROOT)}: {target} (no such file)")
            elif anchor and file.suffix == ".md" and anchor not in _anchors(file):
                broken.append(f"{page.relative_to(ROOT)}: {target} (no such heading)")
    assert not broken, broken


def test_every_image_is_shown_with_the_command_that_makes_it() -> None:
    # Each picture under docs/images is on a page, and `make figures` renders it again.
    shown = {(page.parent / m["target"]).resolve() for page in PAGES
             for m in LINK.finditer(page.read_text()) if m.group(0).startswith("!")}
    makefile = (ROOT / "Makefile").read_text()
    for image in sorted((ROOT / "docs" / "images").glob("*.png")):
        assert image.resolve() in shown, f"{image.name} is on no page"
        assert f"docs/images/{image.name}" in makefile, f"make figures does not draw {image.name}"
    # ... and under each picture (within its caption) stands the command that writes it.
    uncaptioned = []
    for page in PAGES:
        lines = page.read_text().splitlines()
        for number, line in enumerate(lines):
            for match in re.finditer(r"!\[[^\]]*\]\((?P<target>[^)\s]+)\)", line):
                name = Path(match["target"]).name
                caption = LINK.sub("", "\n".join(lines[number:number + 12]))
                if f"docs/images/{name}" not in caption:
                    uncaptioned.append(f"{page.relative_to(ROOT)}:{number + 1}: {name}")
    assert not uncaptioned, f"pictures without the command that draws them: {uncaptioned}"


def _table_rows(text: str) -> list[str]:
    return [line for line in text.splitlines() if line.startswith("| ") and "---" not in line]


def test_performance_page_copies_the_generated_reports_as_they_are() -> None:
    # performance.md shows the peers table and the bench fronts beside the CPU and command;
    # the reports are rewritten by their commands, so the copies must follow them.
    page = (ROOT / "docs" / "performance.md").read_text()
    rows = set(_table_rows(page))
    for report in ("peers.md", "bench.md", "bench-shadows-textures.md"):
        text = (ROOT / "docs" / report).read_text()
        if "## Every setting" in text:
            text = text[:text.index("## Every setting")]  # the fronts only
        missing = [row for row in _table_rows(text) if row not in rows]
        assert not missing, (f"docs/performance.md lacks {len(missing)} rows of docs/{report}"
                             f" (copy them again after regenerating it): {missing[:2]}")


def test_nothing_refers_outside_the_repository() -> None:
    offending = []
    for folder in ("docs", "pyshade", "shaders", "examples", "tests", "benchmarks", "scenes",
                   "scripts", ".ci"):
        for path in sorted((ROOT / folder).rglob("*")):
            if (path.suffix in TEXT_SUFFIXES or folder == ".ci") and path.is_file():
                offending += [f"{path.relative_to(ROOT)}: {m.group(0)}"
                              for m in OUTSIDE.finditer(path.read_text(errors="replace"))]
    for name in ("README.md", "Makefile", "pyproject.toml"):
        offending += [f"{name}: {m.group(0)}" for m in OUTSIDE.finditer((ROOT / name).read_text())]
    assert not offending, offending


def test_the_extraction_sees_what_the_pages_hold(tmp_path: Path) -> None:
    # The extractor itself: indented fences, languages, line numbers, a doctest session.
    page = tmp_path / "page.md"
    page.write_text("text\n\n```python\nx = 1\n```\n\n- item\n\n  ```bash\n  make demo\n  ```\n\n"
                    "```pycon\n>>> x + 1\n2\n```\n\n```\nbare\n```\n")
    found = blocks(page)
    assert [(b.language, b.line) for b in found] == [("python", 3), ("bash", 9), ("pycon", 13),
                                                     ("", 18)]
    assert found[1].text == "make demo\n"
    namespace: dict[str, object] = {}
    for block in python_blocks(page):
        block = Block(ROOT / "README.md", block.line, block.language, block.text)
        run_block(block, namespace)
    assert namespace["x"] == 1
    wrong = Block(ROOT / "README.md", 1, "pycon", ">>> 1 + 1\n3\n")
    with pytest.raises(AssertionError, match="1 example"):
        run_block(wrong, {})


def test_a_failing_snippet_names_its_page_and_line() -> None:
    block = Block(ROOT / "README.md", 40, "python", "x = 1\nraise ValueError('boom')\n")
    with pytest.raises(ValueError) as info:
        run_block(block, {})
    frame = info.traceback[-1]
    assert str(frame.path) == "README.md:40" and frame.lineno + 1 == 42  # lineno: 0-based
