"""The paper's walkthrough as a notebook: ``examples/paper.ipynb`` executed with nbclient.

The notebook is ``docs/paper.md`` cell by cell (prose as markdown cells, each Python block as
one code cell, the prompts removed) plus cells tagged ``display`` that show the report and
its figures.  The test checks that the notebook is in step with the document, runs it in a
fresh ``python3`` kernel, and compares every code cell's printed and displayed text with the
outputs the document expects (which the doctest of ``docs/paper.md`` checks against the
paper); the display cells must give an HTML Table 1 and 2 and three inline PNG figures.

Run this file as a script to rewrite the notebook from the document (executed, so that the
stored notebook shows its outputs and figures).
"""

import doctest
import os
import re
import sys
from pathlib import Path

import nbclient      # the [test] extra installs nbclient, nbformat and ipykernel: no skip
import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[2]
DOC = ROOT / "docs" / "paper.md"
NOTEBOOK = ROOT / "examples" / "paper.ipynb"

#: The first cell: inline figures, and every expression statement displayed (as in a doctest).
SETUP = '%matplotlib inline\n%config InteractiveShell.ast_node_interactivity = "all"'

#: Display cells, inserted before the document's last code block (its "In a notebook" part).
DISPLAY = ["report", "report.plot()", 'report.plot("modes")', 'report.plot("transitions")']

_BLOCK = re.compile(r"^```python\n(.*?)^```\n", re.S | re.M)


def doc_parts(text):
    """``[("markdown", text) | ("code", source, expected), ...]`` of a markdown document."""
    parser = doctest.DocTestParser()
    parts, pos = [], 0
    for m in _BLOCK.finditer(text):
        prose = text[pos:m.start()].strip()
        if prose:
            parts.append(("markdown", prose))
        examples = parser.get_examples(m.group(1))
        source = "".join(ex.source for ex in examples).rstrip("\n")
        parts.append(("code", source, "".join(ex.want for ex in examples)))
        pos = m.end()
    tail = text[pos:].strip()
    if tail:
        parts.append(("markdown", tail))
    return parts


def build_notebook(text):
    """The notebook of the document ``text`` (unexecuted)."""
    v4 = nbformat.v4
    parts = doc_parts(text)
    last_code = max(i for i, p in enumerate(parts) if p[0] == "code")
    cells = [v4.new_code_cell(SETUP, metadata={"tags": ["setup"]})]
    for i, part in enumerate(parts):
        if i == last_code:
            cells += [v4.new_code_cell(src, metadata={"tags": ["display"]}) for src in DISPLAY]
        if part[0] == "markdown":
            cells.append(v4.new_markdown_cell(part[1]))
        else:
            cells.append(v4.new_code_cell(part[1]))
    nb = v4.new_notebook(cells=cells)
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nb.metadata["language_info"] = {"name": "python"}
    return nb


def _squeeze(text):
    # IPython's pretty printer wraps long reprs where doctest prints one line
    return "".join(text.split())


def _cell_text(cell):
    out = []
    for o in cell.get("outputs", []):
        if o["output_type"] == "stream" and o["name"] == "stdout":
            out.append(o["text"])
        elif o["output_type"] in ("execute_result", "display_data") and "text/plain" in o["data"]:
            out.append(o["data"]["text/plain"])
    return "".join(out)


def _cells(nb, kind):
    return [c for c in nb.cells if c.cell_type == kind and not c.metadata.get("tags")]


@pytest.fixture(scope="module")
def kernel_env(tmp_path_factory):
    """A ``python3`` kernelspec for this interpreter, first on the kernel search path.

    ``pip install ipykernel`` provides one already; writing our own makes the kernel this
    test's interpreter (with its environment), whatever ``python`` is on the PATH.
    """
    from ipykernel.kernelspec import write_kernel_spec
    from jupyter_client.kernelspec import KernelSpecManager

    share = tmp_path_factory.mktemp("jupyter")
    write_kernel_spec(str(share / "kernels" / "python3"))
    old = os.environ.get("JUPYTER_PATH")
    os.environ["JUPYTER_PATH"] = str(share) + (os.pathsep + old if old else "")
    try:
        spec = KernelSpecManager().get_kernel_spec("python3")
        assert spec.argv[0] == sys.executable
        yield
    finally:
        if old is None:
            os.environ.pop("JUPYTER_PATH", None)
        else:
            os.environ["JUPYTER_PATH"] = old


def execute(nb):
    """Run ``nb`` in place in a ``python3`` kernel started in the repository root."""
    env_path = os.environ.get("PYTHONPATH")
    # the kernel imports this checkout's packages first
    os.environ["PYTHONPATH"] = str(ROOT) + (os.pathsep + env_path if env_path else "")
    try:
        nbclient.NotebookClient(nb, timeout=120, kernel_name="python3", record_timing=False,
                                resources={"metadata": {"path": str(ROOT)}}).execute()
    finally:
        if env_path is None:
            del os.environ["PYTHONPATH"]
        else:
            os.environ["PYTHONPATH"] = env_path
    return nb


@pytest.fixture(scope="module")
def executed(kernel_env):
    nb = nbformat.read(str(NOTEBOOK), as_version=4)
    for cell in nb.cells:                       # run it afresh, not the stored outputs
        if cell.cell_type == "code":
            cell.outputs, cell.execution_count = [], None
    return execute(nb)


def test_notebook_is_the_document():
    assert sorted(p.name for p in NOTEBOOK.parent.glob("*.ipynb")) == [NOTEBOOK.name]
    nb = nbformat.read(str(NOTEBOOK), as_version=4)
    nbformat.validate(nb)
    fresh = build_notebook(DOC.read_text())
    assert [(c.cell_type, c.source) for c in nb.cells] == \
        [(c.cell_type, c.source) for c in fresh.cells], \
        "examples/paper.ipynb is out of step with docs/paper.md: run tests/mech/test_paper_notebook.py"
    assert nb.metadata["kernelspec"]["name"] == "python3"


def test_notebook_outputs_are_the_documents(executed):
    expected = [p[2] for p in doc_parts(DOC.read_text()) if p[0] == "code"]
    cells = _cells(executed, "code")
    assert len(cells) == len(expected) > 10
    for cell, want in zip(cells, expected):
        assert not [o for o in cell.outputs if o["output_type"] == "error"], cell.source
        got = _cell_text(cell)
        # the document's "..." stands for an elided part (only in tracebacks; none here)
        assert _squeeze(got) == _squeeze(want), (cell.source, got, want)


def test_notebook_displays_tables_and_figures(executed):
    shown = [c for c in executed.cells if "display" in c.metadata.get("tags", [])]
    assert [c.source for c in shown] == DISPLAY
    html = shown[0].outputs[0]["data"]["text/html"]
    assert "<caption>Table 1. Motion modes</caption>" in html
    assert "<caption>Table 2. Transition configurations</caption>" in html
    assert "T(2^4) I" in html and "isosceles trapezium" in html
    for cell in shown[1:]:
        images = [o for o in cell.outputs if "image/png" in o.get("data", {})]
        assert len(images) == 1, cell.source
        assert len(images[0]["data"]["image/png"]) > 10000       # base64 of a real figure
        assert "<Figure size" in images[0]["data"]["text/plain"]


if __name__ == "__main__":
    # the stored notebook carries its outputs, so that it reads with the figures inline
    nbformat.write(execute(build_notebook(DOC.read_text())), str(NOTEBOOK))
    print(f"wrote {NOTEBOOK.relative_to(ROOT)}")
