"""Paths and flags shared by tests/unit and tests/book (tests/conftest.py puts this folder on sys.path)."""

from __future__ import annotations

import os
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
HTML = ROOT / "_build" / "html"
CHROMIUM = Path("/usr/bin/chromium")
#: Set by CI: a missing browser is then a failure, not a skip.
REQUIRE_BROWSER = os.environ.get("THANDLE_REQUIRE_BROWSER") == "1"
#: Set by `make test` when it builds the PDF while the tests run (see :func:`wait_for_pdf`).
PDF_COMING = os.environ.get("THANDLE_PDF_COMING") == "1"
#: Written by `make test` when that PDF build ends: its exit status.
PDF_STATUS = ROOT / "_build" / "pdf.status"
PDF_LOG = ROOT / "_build" / "pdf.log"
