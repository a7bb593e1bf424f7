"""docs/python.md runs as written: its sh block, then its python blocks in order in one namespace;
the worked example's table is the README's demo table, cell for cell."""
import os
import pathlib
import re
import subprocess

import slidelab
from conftest import ROOT


def blocks(path, fence):
    text = (ROOT / path).read_text()
    return re.findall(r"^```" + fence + r"\n(.*?)^```", text, flags=re.S | re.M)


def readme_table():
    """The README's demo table: label -> cells, split at two or more spaces."""
    text = (ROOT / "README.md").read_text()
    block = text[text.index("\nscenario "):]
    block = block[:block.index("```")]
    rows = {}
    for line in block.strip().splitlines():
        if line.startswith("* "):
            continue  # a note under the table (a peaks method's qualifier), not a row
        cells = re.split(r"\s{2,}", line.strip())
        rows[cells[0]] = cells[1:]
    return rows


def run_sh(script):
    """A doc's sh block with PYTHONPATH pointing at this build's package (the docs say build/python)."""
    build = pathlib.Path(slidelab.__file__).resolve().parents[2]  # BUILD/python/slidelab/__init__.py
    script = script.replace("$PWD/build/python", str(build / "python"))
    done = subprocess.run(["bash", "-euc", script], capture_output=True, text=True, cwd=ROOT)
    assert done.returncode == 0, done.stderr
    return done.stdout


def test_the_sh_blocks_import_the_module():
    (sh,) = [b for b in blocks("docs/python.md", "sh") if "import slidelab" in b]
    out = run_sh(sh)
    assert out.split()[0] == slidelab.__version__ and "coupled" in out
    readme = [b for b in blocks("README.md", "sh") if "import slidelab" in b]
    assert len(readme) == 1
    assert run_sh(readme[0]).strip() == "88"  # the README's slip episodes of the free study


def test_the_python_blocks_run_and_reproduce_the_readme_table():
    os.makedirs(ROOT / "out", exist_ok=True)
    namespace = {}
    for block in blocks("docs/python.md", "python"):
        exec(compile(block, "docs/python.md", "exec"), namespace)
    table = namespace["table"]
    expected = readme_table()
    assert [f"{s}" for s in table.columns.get_level_values(0)] == expected["scenario"]
    assert list(table.columns.get_level_values(1)) == expected["engine"]
    for label, cells in expected.items():
        if label in ("scenario", "engine"):
            continue
        assert list(table.loc[label]) == cells, label
    assert (ROOT / "out" / "python_figure7.png").stat().st_size > 10000
