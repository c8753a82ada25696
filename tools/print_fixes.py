"""Local Sphinx extension: the printed book (``make pdf``) and the link to it.

- For LaTeX myst-nb picks a cell's ``text/html`` output (``nb_mime_priority_overrides``): an
  animation (matplotlib's jshtml) is printed as its first frame with its alt text, any other
  HTML output as a note that it runs in the HTML pages; the 3D view of the prose
  (``<div class="thandle-flip3d">``) as ``thandle-flip3d-still.png`` with a description.
- Classic math fonts (:func:`_classic_math`); ``tools/latex/bbm.sty`` stands in for ``bbm``,
  which Debian ships only in texlive-fonts-extra.
- Every HTML page's download menu links ``thandle-book.pdf`` once ``make pdf`` has built it, or
  while ``make test`` builds it beside the tests (``THANDLE_PDF_COMING=1``).
"""

from __future__ import annotations

import base64
import hashlib
import html as html_lib
import os
import re
from pathlib import Path

from compat import PARALLEL_SAFE
from docutils import nodes
from page_files import FLIP3D, ancestors
from sphinx.util import logging

from thandle.explorer_model import SLIDERS

logger = logging.getLogger(__name__)

PDF_NAME = "thandle-book.pdf"
INTERACTIVE_NOTE = (
    "An interactive element of the HTML version of the book is not printed here; "
    "it runs in the HTML pages and in the live notebook."
)

# matplotlib's to_jshtml breaks the base64 into lines ending in a backslash
_FRAME = re.compile(r"data:image/(png|jpeg);base64,([A-Za-z0-9+/=\\\n]+)")
_ALT = re.compile(r'<img id="_anim_img[^"]*" alt="([^"]*)"')


def still_frame(raw_html: str) -> tuple[str, bytes, str] | None:
    """The first frame of a jshtml animation: (extension, image bytes, alt text), or None."""
    frame = _FRAME.search(raw_html)
    if frame is None or "_anim_img" not in raw_html:
        return None
    data = base64.b64decode(re.sub(r"[\\\n]", "", frame.group(2)), validate=True)
    alt = _ALT.search(raw_html)
    text = html_lib.unescape(alt.group(1)) if alt else "An animation."
    return ("png" if frame.group(1) == "png" else "jpg"), data, text


def _in_cell_output(node) -> bool:
    classes = (c for n in ancestors(node) for c in n["classes"])
    return any("cell_output" in c or c == "output" for c in classes)


def _print_animations(app, doctree, docname) -> None:
    if app.builder.format != "latex":
        return
    outdir = Path(app.outdir)
    for raw in list(doctree.findall(nodes.raw)):
        if "html" not in raw.get("format", "").split():
            continue
        if not _in_cell_output(raw):
            if FLIP3D in raw.astext():
                _print_flip3d(app, raw)
            continue  # other HTML written in the prose: the LaTeX writer skips it, as always
        found = still_frame(raw.astext())
        if found is None:
            # Some other HTML output of a cell (an interactive element): say so.
            raw.replace_self(_note(INTERACTIVE_NOTE))
            logger.info("print_fixes: an HTML output of %s replaced by a note in the PDF", docname)
            continue
        ext, data, alt = found
        name = f"animation-{hashlib.sha1(data).hexdigest()[:12]}.{ext}"
        _print_still(raw, outdir, name, data, alt, "an animation")


def _print_still(raw, outdir: Path, name: str, data: bytes, alt: str, what: str) -> None:
    """Replace ``raw`` by the still picture ``data`` (written as ``outdir/name``) and a
    sentence: it is a still of ``what``, which plays in the HTML book, then ``alt``."""
    (outdir / name).write_bytes(data)
    image = nodes.image(uri=name, alt=alt, candidates={"*": name}, width="80%")
    note = _note(f"Still frame of {what}, which plays in the HTML version of the book. ", alt)
    raw.replace_self(nodes.container("", image, note, classes=["printed-animation"]))


def _note(emphasized: str, text: str = "") -> nodes.paragraph:
    return nodes.paragraph("", "", nodes.emphasis(text=emphasized), *([nodes.Text(text)] if text else []))


FLIP3D_STILL = Path("_build") / "explorer-data" / "thandle-flip3d-still.png"
FLIP3D_TEXT = (
    f"The book's T-handle (a = {SLIDERS['a'][3]:g}, b = {SLIDERS['b'][3]:g}) at t = 0, spun about its "
    "crossbar x2, which starts out along the fixed angular momentum J (black arrow, up). In the HTML "
    "version of the book this is a 3D view that plays the motion from the exact solution: the crossbar "
    "turns over, end over end, again and again."
)


def _print_flip3d(app, raw) -> None:
    """The 3D view's still first frame and its description, in place of its HTML."""
    still = (Path(app.srcdir) / FLIP3D_STILL).read_bytes()
    _print_still(raw, Path(app.outdir), "flip3d-still.png", still, FLIP3D_TEXT, "a 3D view")


def _classic_math(app, config) -> None:
    """Typeset math with LaTeX's classic fonts, not unicode-math, under which ``\\mathcal``
    must take braces (``_\\mathcal S``, valid TeX, stops the build). The book's math is ASCII
    TeX; the text stays in XeLaTeX's Unicode fonts."""
    elements = dict(config.latex_elements)
    elements["preamble"] = elements.get("preamble", "").replace("\\usepackage{unicode-math}", "")
    config.latex_elements = elements


def _note_pdf(app, config) -> None:
    built = (Path(app.outdir).parent / "latex" / PDF_NAME).is_file()
    coming = os.environ.get("THANDLE_PDF_COMING") == "1"  # make test builds it beside the tests
    # A new dict (not an update in place), so that Sphinx sees the html config change.
    config.html_context = {**config.html_context, "thandle_book_pdf": built or coming}


PDF_BUTTON = dict(type="link", text="Book (.pdf)", icon="fas fa-file-pdf", label="download-book-pdf-button")


def _download_button(app, pagename, templatename, context, doctree) -> None:
    buttons = context.get("header_buttons")
    if buttons and app.config.html_context.get("thandle_book_pdf"):
        url, tooltip = context["pathto"](PDF_NAME, 1), "Download the whole book as a PDF"
        for group in buttons:
            if group.get("label") == "download-buttons":
                group["buttons"].append({**PDF_BUTTON, "url": url, "tooltip": tooltip})
                return


def setup(app):
    app.connect("config-inited", _note_pdf)
    # After sphinx-jupyterbook-latex's config-inited handler (priority 500) writes the preamble.
    app.connect("config-inited", _classic_math, priority=800)
    # After the post-transforms (myst-nb picks the output's MIME type in one of them).
    app.connect("doctree-resolved", _print_animations)
    # After sphinx-book-theme's own handler, which fills header_buttons.
    app.connect("html-page-context", _download_button, priority=950)
    return PARALLEL_SAFE
