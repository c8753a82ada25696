"""Write the static explorer's data, computed by thandle, for `make book`.

Into a folder that ``html_static_path`` serves from ``_static/``: the model's constants, the
book's axis colours and where the region map's axes sit in its image; the live explorer's
region map; the explorer and the 3D view each as one classic script with the model and the
data (browsers refuse ES modules on pages opened from disk); the book's handle at t = 0,
which the 3D view shows without WebGL and the PDF prints.

Usage: ``.venv/bin/python tools/write_explorer_data.py _build/explorer-data``
"""

from __future__ import annotations

import json
import re
import sys
from pathlib import Path

from PIL import Image

from thandle import explorer_model
from thandle.plotting import explorer as explorer_plots
from thandle.plotting.style import AXIS_COLORS, PALETTE

MAP_FILE = "thandle-explorer-map.png"
DATA_FILE = "thandle-explorer-data.mjs"
CLASSIC_FILE = "thandle-explorer-classic.js"
FLIP3D_FILE = "thandle-flip3d.js"
STILL_FILE = "thandle-flip3d-still.png"
SOURCES = Path(__file__).resolve().parent.parent / "explorer"
#: The map's size and resolution in the page (inches, dpi) and its pixels per side.
MAP_FIGSIZE = (6.4, 4.2)
MAP_DPI = 80
MAP_PIXELS = 200


def page_data(image_size: tuple[int, int], bounds: tuple[float, ...]) -> dict:
    """The model's constants plus what the page draws with: colours and the map's axes in its image."""
    width, height = image_size
    left, bottom, axes_width, axes_height = bounds
    return {
        **explorer_model.model_constants(),
        "colors": {"axes": {str(k): v for k, v in AXIS_COLORS.items()}, "palette": PALETTE},
        "map": {
            "image": MAP_FILE,
            "width": width,
            "height": height,
            # the axes' box in image pixels, origin at the top left (as a canvas has it)
            "x0": left * width,
            "x1": (left + axes_width) * width,
            "y0": (1.0 - bottom - axes_height) * height,
            "y1": (1.0 - bottom) * height,
            "a_max": explorer_plots.A_MAX,
            "b_max": explorer_plots.B_MAX,
        },
    }


def classic_script(data: dict, ui_file: str = "thandle-explorer.mjs") -> str:
    """The explorer's modules as one classic script (no import, no export, no import.meta)."""
    model = (SOURCES / "thandle-explorer-model.mjs").read_text()
    names = re.findall(r"^export (?:async )?(?:function|const|let|class) (\w+)", model, flags=re.M)
    model = re.sub(r"^export ", "", model, flags=re.M)
    ui = (SOURCES / ui_file).read_text()
    imports = re.findall(r"^import .*;$", ui, flags=re.M)
    if len(imports) != 2 or "export " in re.sub(r"//.*", "", ui):
        raise SystemExit(f"explorer/{ui_file}: expected exactly two imports and no exports")
    ui = re.sub(r"^import .*;$", "", ui, flags=re.M).replace("import.meta.url", "SCRIPT_URL")
    return (
        "// Written by tools/write_explorer_data.py from explorer/*.mjs and thandle; do not edit.\n"
        "// The static explorer as a classic script, for pages opened from disk (file://).\n"
        '(function () {\n"use strict";\n'
        "const SCRIPT_URL = document.currentScript ? document.currentScript.src : location.href;\n"
        f"const DATA = {json.dumps(data)};\n"
        f"const model = (function () {{\n{model}\nreturn {{ {', '.join(names)} }};\n}})();\n"
        f"{ui}\n}})();\n"
    )


def still_picture() -> bytes:
    """PNG of the explorer's starting handle (the book's) at t = 0, spun as the explorer starts it."""
    from print_fixes import still_frame

    from thandle import THandle
    from thandle.plotting.animation import animation_html, spin_funcanimation

    views = explorer_model.explorer_views()  # the sliders' starting values
    handle = THandle.from_ratios(views.body.a, views.body.b)
    anim = spin_funcanimation(handle, views.motion.omega0, 2.0 * views.motion.flip_interval, frames=2, dpi=80)
    _, picture, _ = still_frame(animation_html(anim, alt="The T-handle at t = 0.", frame_format="png"))
    return picture


def main(target: Path) -> None:
    target.mkdir(parents=True, exist_ok=True)
    image, bounds = explorer_plots.region_background(figsize=MAP_FIGSIZE, dpi=MAP_DPI, n=MAP_PIXELS)
    picture = Image.fromarray(image[..., :3])
    picture.save(target / MAP_FILE, optimize=True)
    data = page_data(picture.size, bounds)
    (target / DATA_FILE).write_text(
        "// Written by tools/write_explorer_data.py from thandle at build time; do not edit.\n"
        f"export default {json.dumps(data, indent=1)};\n"
    )
    (target / CLASSIC_FILE).write_text(classic_script(data))
    (target / FLIP3D_FILE).write_text(classic_script(data, "thandle-flip3d.mjs"))
    (target / STILL_FILE).write_bytes(still_picture())
    print(f"static explorer data in {target}/")


if __name__ == "__main__":
    main(Path(sys.argv[1] if len(sys.argv) > 1 else "_build/explorer-data"))
