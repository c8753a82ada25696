"""The errata data (thandle.errata), its consistency with the errata notebook, and its figure.

The data file and the integral checks themselves are tested in tests/unit/test_errata_data.py."""

import json
import re
from pathlib import Path

import numpy as np
import pytest

from thandle.errata import CONFIRMED, ERRATA, KINDS, SLIP_CHECK_KEYS, find, summary
from thandle.plotting import plot_action_curve

NOTEBOOK = Path(__file__).resolve().parents[2] / "chapters" / "appendix-errata.ipynb"


def test_keys_are_unique_and_kinds_known():
    keys = [e.key for e in ERRATA]
    assert len(keys) == len(set(keys))
    assert all(e.kind in KINDS for e in ERRATA)
    assert len(CONFIRMED) == len(set(CONFIRMED))


def test_every_erratum_has_exactly_one_computed_check_in_the_notebook():
    cells = json.loads(NOTEBOOK.read_text())["cells"]
    code = "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "code")
    recorded = re.findall(r'record\("([^"]+)"\)', code)
    assert sorted(recorded) == sorted(e.key for e in ERRATA)


def test_notebook_labels_each_erratum_and_cites_the_source():
    cells = json.loads(NOTEBOOK.read_text())["cells"]
    text = "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "markdown")
    for e in ERRATA:
        label = "errata-" + re.sub(r"[^a-z0-9]+", "-", e.key.lower()).strip("-")
        assert f"({label})=" in text, label
    assert "{cite}`maurer_thandle`" in text


def test_notebook_shows_each_erratum_as_listed_in_thandle_errata():
    """thandle.errata is the one list of slips: the page shows its text, not a copy that could drift."""
    cells = json.loads(NOTEBOOK.read_text())["cells"]
    text = "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "markdown")
    for e in ERRATA:
        for field in ("where", "source", "correct", "check"):
            assert getattr(e, field).rstrip(".") in text, (e.key, field)


def test_notebook_says_whose_slip_each_erratum_is():
    cells = json.loads(NOTEBOOK.read_text())["cells"]
    text = "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "markdown")
    for e in ERRATA:
        label = "errata-" + re.sub(r"[^a-z0-9]+", "-", e.key.lower()).strip("-")
        section = text.split(f"({label})=", 1)[1].split("\n(errata-", 1)[0]
        if e.origin == "conversion":
            assert "*Origin:* probably a conversion artifact" in section and e.origin_note in section, e.key
        else:
            assert "*Origin:* the author's slip." in section, e.key


def test_integral_checks_of_the_notebook_call_thandle_errata():
    cells = json.loads(NOTEBOOK.read_text())["cells"]
    code = "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "code")
    called = set(re.findall(r'slip_check\("([^"]+)"\)', code))
    assert {k for k in SLIP_CHECK_KEYS if k.startswith("5.1-")} <= called
    assert called <= {e.key for e in ERRATA}
    assert "def stem(" not in code and "def bar(" not in code  # no integrals repeated in the notebook


def test_summary_counts_and_reports_failures():
    everything = {e.key: True for e in ERRATA}
    assert summary(everything) == f"{len(ERRATA)} slips, all checks pass"
    one_bad = dict(everything, **{ERRATA[0].key: False})
    assert "1 checks FAIL" in summary(one_bad) and ERRATA[0].key in summary(one_bad)


# Bad values of each argument are the battery's (tests/unit/test_bad_input.py); here a key
# that names no erratum, a KeyError as a dict lookup gives.
def test_find_unknown_key():
    with pytest.raises(KeyError, match="no-such"):
        find("no-such")
    assert find(ERRATA[-1].key) is ERRATA[-1]


def test_action_curve_draws_the_saddle_figure():
    eps = np.linspace(-1, 1, 7)
    fig = plot_action_curve(
        eps, {"lowest mode": -(eps**2), "second mode": eps**2}, ylabel="S (J s)", xlabel="amplitude"
    )
    ax = fig.axes[0]
    assert len(ax.lines) == 3 and ax.get_xlabel() == "amplitude" and ax.get_ylabel() == "S (J s)"
    assert [line.get_label() for line in ax.lines] == ["lowest mode", "second mode", "true path"]
    assert ax.lines[0].get_linestyle() != ax.lines[1].get_linestyle()  # told apart without colour
    np.testing.assert_allclose(ax.lines[2].get_xydata(), [[0.0, 0.0]])  # the true path, at eps = 0
    # the single-curve call of chapter 3 still works
    assert len(plot_action_curve(eps, eps**2).axes[0].lines) == 2
