"""examples/table2.ipynb runs from top to bottom with nbclient: no cell raises."""

from __future__ import annotations

import nbformat
from nbclient import NotebookClient

from conftest import ROOT


def test_the_table2_notebook_runs(tmp_path):
    nb = nbformat.read(ROOT / "examples" / "table2.ipynb", as_version=4)
    NotebookClient(nb, timeout=900, kernel_name="python3", resources={"metadata": {"path": str(ROOT)}}).execute()
    images = [o for c in nb.cells for o in c.get("outputs", []) if "image/png" in o.get("data", {})]
    assert len(images) == 2, "the notebook draws the success curves and one run's time series"
    # The executed notebook, for a person to look at (python/tests leave it in tmp).
    nbformat.write(nb, tmp_path / "table2.ipynb")
