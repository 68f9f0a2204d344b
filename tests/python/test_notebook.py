"""examples/knee_study.ipynb runs from top to bottom in a fresh kernel: the validation table,
Fig. 8 and the drawer test; its cells assert what they show (the table's counts agree with
the report, the simulated peaks are the validation sweep's and fall with the posterior force,
the ACL-deficient drawer is looser than the intact one)."""
import pathlib

import pytest

nbformat = pytest.importorskip("nbformat")
nbclient = pytest.importorskip("nbclient")

NOTEBOOK = pathlib.Path(__file__).resolve().parents[2] / "examples" / "knee_study.ipynb"


def test_the_notebook_runs_and_its_checks_hold(tmp_path):
    nb = nbformat.read(NOTEBOOK, as_version=4)
    client = nbclient.NotebookClient(nb, timeout=120, kernel_name="python3",
                                     resources={"metadata": {"path": str(tmp_path)}})
    client.execute()  # raises CellExecutionError naming the cell when an assert fails
    outputs = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])]
    text = "".join(o.get("text", "") for o in outputs)
    assert "of 11 bands pass" in text
    assert "intact" in text and "cut_ACLa+ACLp" in text
    images = [o for o in outputs if "image/png" in o.get("data", {})]
    assert len(images) == 2  # Fig. 8 and the drawer
