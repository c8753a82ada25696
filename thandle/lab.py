r"""A phone-toss lab: gyroscope recordings, their free flights, and the moments they reveal.

A smartphone's gyroscope measures the angular velocity of the phone in the phone's own
axes (x across the screen, y along it, z out of the screen), which is exactly the
body-frame :math:`\boldsymbol\omega(t)` of Euler's equations. The free app phyphox
records it ("Gyroscope (rotation rate)" experiment) and exports it as a CSV file. This
module reads such an export (:func:`read_phyphox`), finds the intervals in which the
tossed phone flew freely (:func:`free_flights`) and fits the exact torque-free solution
of :mod:`thandle.euler` to them (:func:`fit_free_rotation`), which gives the ratios of
the phone's principal moments of inertia.

The book ships no real recording, so the module also simulates one, with the
imperfections of a real gyroscope (:func:`simulate_tosses`), and writes it in phyphox's
format (:func:`write_phyphox`); every function works the same on a real export.

Examples
--------
>>> moments = box_moments(0.071, 0.147, 0.008)          # a phone-sized box
>>> sim = simulate_tosses(moments, [[15.0, 0.5, 0.5]], [0.8], noise=0.02, seed=3)
>>> flights = free_flights(sim.recording)
>>> bool(np.allclose(flights, sim.flights, atol=0.02))   # found to 20 ms
True
>>> fit = fit_free_rotation(sim.recording.t, sim.recording.omega, flights)
>>> bool(np.allclose(fit.moments, moments, rtol=0.02))
True
"""

from __future__ import annotations

import io
import itertools
import math
import numbers
import os
import re
import zipfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np
from scipy.optimize import least_squares
from scipy.spatial.transform import Rotation

from ._kernels.euler import torque_free_exact
from ._validation import (
    choice,
    count,
    flag,
    increasing_times,
    nonnegative_number,
    positive_array,
    positive_number,
    principal_moments_array,
    real_array,
    text,
)

__all__ = [
    "Recording",
    "read_phyphox",
    "write_phyphox",
    "free_flights",
    "fit_free_rotation",
    "simulate_tosses",
    "box_moments",
    "example_tosses",
    "EXPORT_SETTINGS",
    "EXAMPLE_PHONE",
]

#: phyphox's CSV export settings (the names in its "Export data" menu), separator and decimal mark.
EXPORT_SETTINGS = {
    "CSV (Comma, decimal point)": (",", "."),
    "CSV (Tabulator, decimal point)": ("\t", "."),
    "CSV (Semicolon, decimal point)": (";", "."),
    "CSV (Tabulator, decimal comma)": ("\t", ","),
    "CSV (Semicolon, decimal comma)": (";", ","),
}
_DEFAULT_EXPORT = "CSV (Comma, decimal point)"
_RAW_DATA = "Raw Data.csv"  # the export set of phyphox's gyroscope experiment
_HEADER = (
    "Time (s)",
    "Gyroscope x (rad/s)",
    "Gyroscope y (rad/s)",
    "Gyroscope z (rad/s)",
    "Absolute (rad/s)",
)
_GYRO = re.compile(r"gyroscope\s+([xyz])\b", re.IGNORECASE)
_HOW_TO_RECORD = (
    "record with phyphox's experiment 'Gyroscope (rotation rate)' and export its 'Raw Data' "
    f"with the setting '{_DEFAULT_EXPORT}'"
)


# --------------------------------------------------------------------------------------
# the recording


@dataclass(frozen=True)
class Recording:
    """A gyroscope recording: times and the angular velocity in the phone's axes.

    Parameters
    ----------
    t : array_like, shape (n,)
        Sample times (s), strictly increasing, at least two.
    omega : array_like, shape (n, 3)
        Angular velocity (rad/s) in the phone's axes x, y, z at those times.
    device : str, optional
        The phone's model, where the export's metadata gives it.
    source : str, optional
        The file or folder the recording was read from.
    started : str, optional
        When the recording started, as phyphox wrote it (``meta/time.csv``).

    Examples
    --------
    >>> rec = Recording([0.0, 0.01], [[0.0, 0.0, 1.0], [0.0, 0.0, 1.0]])
    >>> rec.omega.shape, rec.device
    ((2, 3), None)
    """

    t: np.ndarray
    omega: np.ndarray
    device: str | None = None
    source: str | None = None
    started: str | None = None

    def __post_init__(self) -> None:
        times = increasing_times("t", self.t, min_size=2)
        omega = real_array("omega", self.omega, shape=(times.size, 3))
        for array in (times, omega):
            array.setflags(write=False)
        object.__setattr__(self, "t", times)
        object.__setattr__(self, "omega", omega)
        for name in ("device", "source", "started"):
            object.__setattr__(self, name, text(name, getattr(self, name), allow_none=True))

    @property
    def rate(self) -> float:
        """Mean sampling rate (Hz)."""
        return (self.t.size - 1) / float(self.t[-1] - self.t[0])


class SimulatedTosses(NamedTuple):
    """What :func:`simulate_tosses` returns: the recording and the truth behind it."""

    recording: Recording
    flights: np.ndarray  # (k, 2): release and catch of each toss (s)
    omega0: np.ndarray  # (k, 3): angular velocity at each release, phone axes, without bias (rad/s)


# --------------------------------------------------------------------------------------
# reading and writing phyphox's export


def _path(name: str, value: Any, must_exist: bool = True) -> Path:
    if not isinstance(value, (str, os.PathLike)) or isinstance(value, bytes):
        raise TypeError(f"{name} must be a file or folder name (str or os.PathLike), got {value!r}")
    path = Path(value)
    if must_exist and not path.exists():
        raise ValueError(f"{name} must name an existing file or folder, got {value!r}")
    return path


def read_phyphox(path) -> Recording:
    """Read a phyphox export of the "Gyroscope (rotation rate)" experiment.

    ``path`` is any of the three forms phyphox produces: the zip file it shares, the
    folder that zip unpacks to (``Raw Data.csv`` and the optional ``meta/device.csv``,
    ``meta/time.csv``), or the CSV file itself. Its header is
    ``"Time (s)","Gyroscope x (rad/s)","Gyroscope y (rad/s)","Gyroscope z (rad/s)","Absolute (rad/s)"``.
    Every CSV setting of phyphox's export menu is read (:data:`EXPORT_SETTINGS`: comma,
    tab or semicolon separated, decimal point or decimal comma); an Excel export is
    refused with the setting to choose instead.

    Parameters
    ----------
    path : str or os.PathLike
        The zip, the folder or the CSV file.

    Returns
    -------
    Recording
        Times (s), omega (rad/s) in the phone's axes, the device model where
        ``meta/device.csv`` gives it, the source path and the start time.

    Raises
    ------
    ValueError
        Naming the problem: not a phyphox export, a recording of another experiment
        (the accelerometer's), an empty file or one with a header only, a value that is
        not a number (phyphox writes NaN where a column ran short), times that do not
        increase.

    Examples
    --------
    >>> import tempfile
    >>> rec = Recording(np.linspace(0.0, 1.0, 101), np.ones((101, 3)), device="Phone 1")
    >>> folder = tempfile.mkdtemp()
    >>> exported = write_phyphox(rec, Path(folder) / "toss.zip", export="CSV (Semicolon, decimal comma)")
    >>> back = read_phyphox(exported)
    >>> back.device, back.t.size, bool(np.allclose(back.omega, 1.0))
    ('Phone 1', 101, True)
    """
    source = _path("path", path)
    if source.suffix.lower() in (".xls", ".xlsx"):
        raise ValueError(
            f"path {str(source)!r} is an Excel export, which this reader does not read: "
            f"export again from phyphox with the setting '{_DEFAULT_EXPORT}' (or another CSV setting)"
        )
    if source.is_dir():
        raw, meta = _read_folder(source)
    elif zipfile.is_zipfile(source):
        raw, meta = _read_zip(source)
    else:
        raw, meta = _read_text(source, "path"), _sibling_meta(source)
    t, omega, separator = _parse_raw_data(raw, str(source))
    device, started = _parse_meta(meta, separator)
    return Recording(t, omega, device=device, source=str(source), started=started)


def _read_text(file: Path, what: str) -> str:
    data = file.read_bytes()
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError:
        raise ValueError(f"{what} {str(file)!r} is not a text file, so not a phyphox CSV export") from None


def _read_folder(folder: Path) -> tuple[str, dict[str, str]]:
    raw = folder / _RAW_DATA
    if not raw.is_file():
        found = sorted(p.name for p in folder.glob("*.csv"))
        raise ValueError(
            f"path {str(folder)!r} is a folder without {_RAW_DATA!r} (it holds {found}), "
            f"so not a phyphox export of the gyroscope: {_HOW_TO_RECORD}"
        )
    meta = {}
    for name in ("device.csv", "time.csv"):
        file = folder / "meta" / name
        if file.is_file():
            meta[name] = _read_text(file, "path")
    return _read_text(raw, "path"), meta


def _read_zip(file: Path) -> tuple[str, dict[str, str]]:
    with zipfile.ZipFile(file) as archive:
        names = archive.namelist()
        raws = [n for n in names if n.rsplit("/", 1)[-1] == _RAW_DATA]
        if not raws:
            raise ValueError(
                f"path {str(file)!r} is a zip without {_RAW_DATA!r} (it holds {sorted(names)[:6]}), "
                f"so not a phyphox export of the gyroscope: {_HOW_TO_RECORD}"
            )
        prefix = raws[0][: -len(_RAW_DATA)]
        texts = {}
        for key, member in (("raw", raws[0]), ("device.csv", prefix + "meta/device.csv")):
            if member in names:
                texts[key] = archive.read(member).decode("utf-8-sig", errors="replace")
        if prefix + "meta/time.csv" in names:
            texts["time.csv"] = archive.read(prefix + "meta/time.csv").decode("utf-8-sig", errors="replace")
    raw = texts.pop("raw")
    return raw, texts


def _sibling_meta(file: Path) -> dict[str, str]:
    """The meta folder beside a ``Raw Data.csv`` of an unpacked export, if there is one."""
    meta = {}
    for name in ("device.csv", "time.csv"):
        candidate = file.parent / "meta" / name
        if file.name == _RAW_DATA and candidate.is_file():
            meta[name] = _read_text(candidate, "path")
    return meta


def _fields(line: str, separator: str) -> list[str]:
    return [cell.strip().strip('"').strip() for cell in line.split(separator)]


def _separator(header: str, where: str) -> str:
    counts = {sep: header.count(sep) for sep in (",", "\t", ";")}
    separator = max(counts, key=counts.get)
    if counts[separator] == 0:
        raise ValueError(
            f"path {where!r} does not start with a header of named columns, so it is not a phyphox "
            f"CSV export: {_HOW_TO_RECORD}"
        )
    return separator


def _parse_raw_data(raw: str, where: str) -> tuple[np.ndarray, np.ndarray, str]:
    """Times, omega and the separator of the CSV text ``raw`` (``where`` names it in errors)."""
    lines = raw.splitlines()
    while lines and not lines[-1].strip():
        lines.pop()
    if not lines:
        raise ValueError(f"path {where!r} is empty: no header and no samples ({_HOW_TO_RECORD})")
    separator = _separator(lines[0], where)
    names = _fields(lines[0], separator)
    axes = {}
    for index, name in enumerate(names):
        match = _GYRO.match(name)
        if match:
            axes[match.group(1).lower()] = index
    time_column = next((i for i, name in enumerate(names) if name.lower().startswith("time")), None)
    if time_column is None or set(axes) != {"x", "y", "z"}:
        other = "another phyphox experiment" if time_column is not None else "no phyphox export"
        raise ValueError(
            f"path {where!r} has the columns {names}, not those of a gyroscope recording "
            f"({', '.join(_HEADER[:4])}): it is {other}; {_HOW_TO_RECORD}"
        )
    if len(lines) < 3:
        got = "a header only" if len(lines) == 1 else "a header and one sample"
        raise ValueError(f"path {where!r} has {got}: a recording needs at least two samples")
    body = "\n".join(lines[1:])
    if separator != "," and "," in body:
        body = body.replace(",", ".")  # the settings with a decimal comma
    columns = [time_column, axes["x"], axes["y"], axes["z"]]
    try:
        data = np.loadtxt(io.StringIO(body), delimiter=separator, usecols=columns, ndmin=2)
    except ValueError as error:
        raise ValueError(
            f"path {where!r} has a line that is not {len(names)} numbers separated by {separator!r} "
            f"({error}); export again from phyphox with one of its CSV settings, e.g. '{_DEFAULT_EXPORT}'"
        ) from None
    bad = ~np.all(np.isfinite(data), axis=1)
    if np.any(bad):
        rows = np.flatnonzero(bad)
        raise ValueError(
            f"path {where!r} has {rows.size} line(s) with a value that is not a number (NaN), the first "
            f"at line {rows[0] + 2}: phyphox writes NaN where a column has fewer values than the time; "
            "cut those lines or record again"
        )
    t = data[:, 0]
    steps = np.flatnonzero(np.diff(t) <= 0)
    if steps.size:
        k = steps[0]
        raise ValueError(
            f"path {where!r} has times that do not increase: {t[k]!r} s at line {k + 2} is followed by "
            f"{t[k + 1]!r} s at line {k + 3}"
        )
    return t, data[:, 1:], separator


def _parse_meta(meta: dict[str, str], separator: str) -> tuple[str | None, str | None]:
    """The device model (``meta/device.csv``) and the start time (``meta/time.csv``), where given."""
    device = started = None
    for line in meta.get("device.csv", "").splitlines()[1:]:
        cells = _fields(line, separator)
        if len(cells) >= 2 and cells[0] == "deviceModel" and cells[1]:
            device = cells[1]
    for line in meta.get("time.csv", "").splitlines()[1:]:
        cells = _fields(line, separator)
        if len(cells) >= 4 and cells[0] == "START" and cells[3] and started is None:
            started = cells[3]
    return device, started


def _java_number(x: float) -> str:
    """A number as phyphox writes it (Java's pattern ``0.000000000E0``): ``3.292241666E-2``."""
    mantissa, exponent = f"{x:.9E}".split("E")
    return f"{mantissa}E{int(exponent)}"


def write_phyphox(recording, path, export=_DEFAULT_EXPORT, layout="zip") -> Path:
    """Write a recording as phyphox exports its "Gyroscope (rotation rate)" experiment.

    Parameters
    ----------
    recording : Recording
        What to write.
    path : str or os.PathLike
        The zip file (``layout="zip"``), the folder (``"folder"``: ``Raw Data.csv`` and
        ``meta/``) or the CSV file (``"csv"``) to write; an existing one is replaced.
    export : str, optional
        One of phyphox's CSV settings, the keys of :data:`EXPORT_SETTINGS`.
    layout : {'zip', 'folder', 'csv'}, optional
        The zip phyphox shares, the folder it unpacks to, or the CSV file alone.

    Returns
    -------
    pathlib.Path
        The path written.

    Examples
    --------
    >>> import tempfile
    >>> rec = Recording([0.0, 0.03292241666], [[0.0, 1.0, 0.0], [0.0, 1.0, 0.0]])
    >>> out = write_phyphox(rec, Path(tempfile.mkdtemp()) / "Raw Data.csv", layout="csv")
    >>> print(out.read_text().splitlines()[2])
    3.292241666E-2,0.000000000E0,1.000000000E0,0.000000000E0,1.000000000E0
    """
    if not isinstance(recording, Recording):
        raise TypeError(f"recording must be a Recording, got {recording!r}")
    target = _path("path", path, must_exist=False)
    export = choice("export", export, tuple(EXPORT_SETTINGS))
    layout = choice("layout", layout, ("zip", "folder", "csv"))
    separator, decimal = EXPORT_SETTINGS[export]
    files = _export_files(recording, separator, decimal)
    if layout == "csv":
        target.write_text(files[_RAW_DATA])
    elif layout == "folder":
        (target / "meta").mkdir(parents=True, exist_ok=True)
        for name, content in files.items():
            (target / name).write_text(content)
    else:
        with zipfile.ZipFile(target, "w", compression=zipfile.ZIP_DEFLATED) as archive:
            for name, content in files.items():  # a fixed date: the same recording, the same bytes
                member = zipfile.ZipInfo(name, date_time=(1980, 1, 1, 0, 0, 0))
                member.compress_type = zipfile.ZIP_DEFLATED
                archive.writestr(member, content)
    return target


def _export_files(recording: Recording, separator: str, decimal: str) -> dict[str, str]:
    def number(x: float) -> str:
        written = _java_number(x)
        return written.replace(".", ",") if decimal == "," else written

    quoted = separator.join(f'"{name}"' for name in _HEADER)
    absolute = np.linalg.norm(recording.omega, axis=1)
    rows = [
        separator.join(number(x) for x in (time, *w, size))
        for time, w, size in zip(recording.t.tolist(), recording.omega.tolist(), absolute.tolist())
    ]
    files = {_RAW_DATA: "\n".join([quoted, *rows]) + "\n"}
    device = recording.device or ""
    files["meta/device.csv"] = f'"property"{separator}"value"\n"deviceModel"{separator}"{device}"\n'
    if recording.started is not None:
        events = [("START", recording.t[0]), ("PAUSE", recording.t[-1])]
        lines = [separator.join(('"event"', '"experiment time"', '"system time"', '"system time text"'))]
        lines += [
            separator.join((f'"{event}"', number(time), number(0.0), f'"{recording.started}"'))
            for event, time in events
        ]
        files["meta/time.csv"] = "\n".join(lines) + "\n"
    return files


# --------------------------------------------------------------------------------------
# the free flights


def _tensor_columns(v: np.ndarray) -> np.ndarray:
    """Matrices B(v), shape (n, 3, 6), with ``K v = B(v) k`` for a symmetric K stored as
    ``k = (K11, K22, K33, K12, K23, K13)``."""
    x, y, z = v[:, 0], v[:, 1], v[:, 2]
    o = np.zeros_like(x)
    return np.stack(
        [np.stack([x, o, o, y, o, z], 1), np.stack([o, y, o, x, z, o], 1), np.stack([o, o, z, o, y, x], 1)],
        axis=1,
    )


def _inertia_estimate(w: np.ndarray, rate: np.ndarray) -> np.ndarray:
    """The inertia tensor K (3, 3) in the axes of ``w``, up to a factor, from Euler's equations.

    In any body axes ``K dw/dt = (K w) x w``, which is linear in the six entries of K: the
    estimate is the right singular vector of least singular value of the stacked equations,
    ``(B(dw/dt) + [w]x B(w)) k = 0``, with its sign chosen so that the trace is positive.
    """
    x, y, z = w[:, 0], w[:, 1], w[:, 2]
    cross = np.zeros((w.shape[0], 3, 3))
    cross[:, 0, 1], cross[:, 0, 2], cross[:, 1, 2] = -z, y, -x
    cross[:, 1, 0], cross[:, 2, 0], cross[:, 2, 1] = z, -y, x
    equations = (_tensor_columns(rate) + cross @ _tensor_columns(w)).reshape(-1, 6)
    k = np.linalg.svd(equations, full_matrices=False)[2][-1]
    tensor = np.array([[k[0], k[3], k[5]], [k[3], k[1], k[4]], [k[5], k[4], k[2]]])
    return tensor if np.trace(tensor) > 0 else -tensor


def _aligned_residual(w: np.ndarray, rate: np.ndarray, core: np.ndarray) -> np.ndarray:
    """``|dw/dt - (c_1 w_2 w_3, c_2 w_3 w_1, c_3 w_1 w_2)|`` with the c_k fitted on ``core``:
    Euler's equations in principal axes that are the phone's own."""
    products = np.stack([w[:, 1] * w[:, 2], w[:, 2] * w[:, 0], w[:, 0] * w[:, 1]], axis=1)
    p, r = products[core], rate[core]
    c = np.sum(p * r, axis=0) / np.maximum(np.sum(p * p, axis=0), np.finfo(float).tiny)
    return np.linalg.norm(rate - c * products, axis=1)


def _euler_residual(tensor: np.ndarray, w: np.ndarray, rate: np.ndarray) -> np.ndarray:
    """``|dw/dt - K^-1 ((K w) x w)|`` at each sample (rad/s^2); inf where K is singular."""
    try:
        predicted = np.linalg.solve(tensor, np.cross(w @ tensor, w).T).T
    except np.linalg.LinAlgError:
        return np.full(w.shape[0], np.inf)
    return np.linalg.norm(rate - predicted, axis=1)


def _intervals(name: str, value: Any, times: np.ndarray) -> np.ndarray:
    """Hand-made intervals: shape (k, 2), each start < end, in order, inside the recording."""
    spans = real_array(name, value)
    if spans.ndim == 1 and spans.size == 2:
        spans = spans[None, :]
    if spans.ndim != 2 or spans.shape[1] != 2 or spans.shape[0] == 0:
        raise ValueError(f"{name} must be a list of (start, end) pairs in s, got {value!r}")
    if np.any(spans[:, 1] <= spans[:, 0]):
        raise ValueError(f"{name} must have every start before its end, got {value!r}")
    if np.any(spans[1:, 0] < spans[:-1, 1]):
        raise ValueError(f"{name} must be in order of time and must not overlap, got {value!r}")
    if spans[0, 0] < times[0] or spans[-1, 1] > times[-1]:
        raise ValueError(
            f"{name} must lie within the recording, from {times[0]!r} s to {times[-1]!r} s, got {value!r}"
        )
    return spans


def free_flights(recording, intervals=None, min_spin=3.0, min_duration=0.2, tolerance=6.0) -> np.ndarray:
    """The intervals in which the tossed phone flew freely, found in its gyroscope recording.

    In free flight the angular velocity obeys Euler's equations, whose right-hand side
    is a quadratic form in omega fixed by the body; the throw and the catch are torques
    that no such form describes: they show as jumps in ``d omega / dt``. (A small
    gyroscope bias or a slow decay of the spin by drag changes the residual far less.)
    The search

    1. takes the runs of samples where ``|omega| >= min_spin`` and that last at least
       ``min_duration``;
    2. fits Euler's equations to ``d omega / dt`` (by :func:`numpy.gradient`, second order
       also for uneven sampling) on the central 60 % of the run, by linear least squares:
       ``d omega_x / dt = c_x omega_y omega_z`` and cyclic for principal axes along the
       phone's, and ``K d omega/dt = (K omega) x omega``, linear in the six entries of the
       inertia tensor K, for axes at any angle; the better fit is used;
    3. grows the flight from the middle of the run outwards while the residual of those
       equations stays below ``tolerance`` times its median over the fitted part; two
       samples in a row above it end the flight;
    4. refits on the flight found and grows it once more.

    A flight's ends are the samples next to the first ones that failed: the release and
    the catch lie within a sample of them. Because the model is fitted to each run, the
    body's moments and its orientation in the phone need not be known.

    Parameters
    ----------
    recording : Recording
        The recording.
    intervals : array_like of shape (k, 2), optional
        Hand-made intervals (start, end) in s, returned checked instead of searched for:
        in order, not overlapping, inside the recording.
    min_spin : float, optional
        Smallest ``|omega|`` (rad/s) of a sample in flight; a toss spins at several turns
        per second, a phone in the hand below about 2 rad/s.
    min_duration : float, optional
        Shortest flight reported (s).
    tolerance : float, optional
        Largest residual of Euler's equations in flight, in units of its median over the
        run (for Gaussian noise the median of the residual's length is about 1.5 standard
        deviations of a component).

    Returns
    -------
    ndarray, shape (k, 2)
        Start and end (s) of each flight, in order.

    Examples
    --------
    >>> sim = simulate_tosses([0.8, 0.2, 1.0], [[15.0, 0.5, 0.5], [0.3, 0.5, 12.0]], [0.8, 0.6], seed=5)
    >>> found = free_flights(sim.recording)
    >>> found.shape, bool(np.all(np.abs(found - sim.flights) < 0.02))
    ((2, 2), True)
    >>> free_flights(sim.recording, intervals=[(1.2, 1.8)])
    array([[1.2, 1.8]])
    """
    if not isinstance(recording, Recording):
        raise TypeError(f"recording must be a Recording, got {recording!r}")
    if intervals is not None:
        return _intervals("intervals", intervals, recording.t)
    min_spin = positive_number("min_spin", min_spin)
    min_duration = positive_number("min_duration", min_duration)
    tolerance = positive_number("tolerance", tolerance)
    return _free_flights(recording.t, recording.omega, min_spin, min_duration, tolerance)


def _runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """(first, last) indices of each run of True in ``mask``."""
    edges = np.diff(np.r_[0, mask.astype(np.int8), 0])
    return list(zip(np.flatnonzero(edges == 1).tolist(), (np.flatnonzero(edges == -1) - 1).tolist()))


def _grow(ok: np.ndarray, centre: int) -> tuple[int, int]:
    """The run around ``centre`` in which no two consecutive entries of ``ok`` are False."""
    bad_pairs = ~ok[:-1] & ~ok[1:]  # pair (i, i + 1) both failing
    left = np.flatnonzero(bad_pairs[:centre])
    right = np.flatnonzero(bad_pairs[centre:])
    first = int(left[-1]) + 2 if left.size else 0
    last = centre + int(right[0]) - 1 if right.size else ok.size - 1
    while first < centre and not ok[first]:
        first += 1
    while last > centre and not ok[last]:
        last -= 1
    return first, last


def _flight_residual(w: np.ndarray, rate: np.ndarray, core: np.ndarray) -> np.ndarray:
    """The residual of Euler's equations at every sample, fitted on ``core``: with the
    principal axes along the phone's, or in general axes (the inertia tensor K), whichever
    fits the core better. K is used only where it is well determined (its eigenvalues no
    smaller than 5 % of the largest in size): near a steady spin the data fix it poorly,
    and a nearly singular K would let ``K^-1`` fit any rate of change, the throw's too."""
    aligned = _aligned_residual(w, rate, core)
    tensor = _inertia_estimate(w[core], rate[core])
    sizes = np.abs(np.linalg.eigvalsh(tensor))
    if sizes.min() < 0.05 * sizes.max():
        return aligned
    general = _euler_residual(tensor, w, rate)
    return general if np.median(general[core]) < np.median(aligned[core]) else aligned


def _free_flights(t, w, min_spin, min_duration, tolerance) -> np.ndarray:
    rate = np.gradient(w, t, axis=0)
    found = []
    for a, b in _runs(np.linalg.norm(w, axis=1) >= min_spin):
        if t[b] - t[a] < min_duration or b - a < 20:
            continue
        span = slice(a, b + 1)
        w_run, rate_run = w[span], rate[span]
        margin = (b - a) // 5
        core = np.arange(margin, b - a + 1 - margin)
        first, last = 0, b - a
        for _ in range(2):
            residual = _flight_residual(w_run, rate_run, core)
            level = float(np.median(residual[core]))
            ok = residual <= tolerance * level if level > 0 else residual <= 0
            first, last = _grow(ok, int(core[core.size // 2]))
            if last - first < 12:
                break
            core = np.arange(first + 1, last)
        # the samples next to the first failing ones: the release and the catch lie within them
        start, end = a + max(first - 1, 0), a + min(last + 1, b - a)
        if t[end] - t[start] >= min_duration:
            found.append((t[start], t[end]))
    return np.array(found, dtype=float).reshape(-1, 2)


# --------------------------------------------------------------------------------------
# fitting the exact solution


@dataclass(frozen=True)
class FreeRotationFit:
    """The result of :func:`fit_free_rotation` (built by it; fields in the phone's axes).

    ``moments`` are normalised so that the largest is 1 (its ``moments_std`` is 0: it
    fixes the unit); ``moments_std`` is ``inf`` where the data do not constrain them.
    ``axes`` is the rotation matrix from the principal axes to the phone's axes (the
    identity unless it was fitted): the principal axis k is its column k, and
    ``moments[k]`` belongs to it. ``omega0[i]`` is the angular velocity (bias removed) at
    the start of interval i.
    """

    moments: np.ndarray
    moments_std: np.ndarray
    omega0: np.ndarray
    intervals: np.ndarray
    bias: np.ndarray
    bias_std: np.ndarray
    axes: np.ndarray
    residual_rms: float
    n_samples: int
    parameters: int = field(repr=False)

    def predict(self, t, interval=0) -> np.ndarray:
        """The fitted model of the measured omega (phone axes, bias included) at times ``t``.

        Parameters
        ----------
        t : array_like, shape (n,)
            Times (s) on the recording's clock.
        interval : int, optional
            Which interval's initial condition to start from (0 for the first).

        Returns
        -------
        ndarray, shape (n, 3)
            rad/s.
        """
        times = real_array("t", t, shape=(None,))
        if isinstance(interval, bool) or not isinstance(interval, numbers.Integral):
            raise TypeError(f"interval must be an integer, got {interval!r}")
        if not 0 <= interval < len(self.intervals):
            raise ValueError(f"interval must be from 0 to {len(self.intervals) - 1}, got {interval!r}")
        start = float(self.intervals[interval, 0])
        principal = torque_free_exact(self.moments, self.axes.T @ self.omega0[interval], times - start)
        return principal @ self.axes.T + self.bias


class _Model:
    """The parameter vector of a fit: log(I2/I1), log(I3/I1), omega0 of each interval in the
    principal axes, then the bias and the rotation vector of the axes where they are fitted.

    A finite-difference Jacobian changes one parameter at a time, which leaves the exact
    solution of every interval whose moments and omega0 it does not touch as it was (and
    that of every interval for a column of the bias or the axes): ``residuals`` keeps the
    solutions of the last few parameter vectors, keyed by the bytes of the moments and of
    omega0, and takes them from there instead of solving again (the same numbers).
    """

    def __init__(self, segments, fit_bias: bool, fit_axes: bool) -> None:
        self.segments = segments  # (time since the interval's start, measured omega) per interval
        self.k = len(segments)
        self.fit_bias, self.fit_axes = fit_bias, fit_axes
        self.size = 2 + 3 * self.k + 3 * fit_bias + 3 * fit_axes
        self._solutions: dict[tuple[int, bytes, bytes], np.ndarray] = {}
        # enough for the base point and every column of one Jacobian, twice over
        self._kept = 2 * self.k * (self.size + 1)

    def _solution(self, i: int, moments: np.ndarray, w0: np.ndarray) -> np.ndarray:
        """The exact solution of interval ``i`` (principal axes) from ``w0`` for ``moments``."""
        key = (i, moments.tobytes(), w0.tobytes())
        solution = self._solutions.get(key)
        if solution is None:
            solution = torque_free_exact(moments, w0, self.segments[i][0])
            solution.flags.writeable = False
            if len(self._solutions) >= self._kept:
                del self._solutions[next(iter(self._solutions))]  # the oldest
            self._solutions[key] = solution
        return solution

    def unpack(self, x: np.ndarray):
        # clipped: a step far out must not overflow
        moments = np.exp(np.concatenate(([0.0], np.clip(x[:2], -30.0, 30.0))))
        omega0 = x[2 : 2 + 3 * self.k].reshape(self.k, 3)
        at = 2 + 3 * self.k
        bias = x[at : at + 3] if self.fit_bias else np.zeros(3)
        at += 3 * self.fit_bias
        axes = Rotation.from_rotvec(x[at : at + 3]).as_matrix() if self.fit_axes else np.eye(3)
        return moments, omega0, bias, axes

    def residuals(self, x: np.ndarray) -> np.ndarray:
        moments, omega0, bias, axes = self.unpack(x)
        parts = []
        for i, (w0, (_, measured)) in enumerate(zip(omega0, self.segments)):
            model = self._solution(i, moments, w0)
            if self.fit_axes:  # (the identity otherwise)
                model = model @ axes.T
            parts.append((model + bias - measured).ravel())
        return np.concatenate(parts)


def fit_free_rotation(t, omega, intervals=None, fit_bias=False, fit_axes=False) -> FreeRotationFit:
    r"""Fit the exact torque-free solution of Euler's equations to a measured omega(t).

    The model of interval i is ``omega(t) = A w(t - t_i; I, w0_i) + b``: ``w`` the exact
    solution (:func:`thandle.euler.torque_free_exact`) for the principal moments ``I``
    from ``w0_i`` at the interval's start ``t_i``, ``A`` the rotation from the principal
    axes to the phone's (the identity unless ``fit_axes``), ``b`` a constant gyroscope
    bias (zero unless ``fit_bias``). All intervals share ``I``, ``A`` and ``b``: they are
    tosses of one body. :func:`scipy.optimize.least_squares` minimises the sum of the
    squared differences from the measured omega over every sample and component, started
    from the moments that a linear fit of Euler's equations to ``d omega / dt`` gives (and,
    where that ends far above the noise of the samples, in a local minimum, again from the
    best points of a grid of moment ratios).

    **Only the ratios of the moments can be identified.** Euler's equations
    ``I_1 dw_1/dt = (I_2 - I_3) w_2 w_3`` (and cyclic) are unchanged when all three
    moments are multiplied by one factor, so ``omega(t)`` is the same for a phone and
    for one twice as heavy or of another size with the same mass distribution. The
    equations contain the moments only through ``(I_2 - I_3)/I_1`` and its cyclic
    partners, which fix the two ratios. The moments are therefore fitted as
    ``log(I_2/I_1)``, ``log(I_3/I_1)`` and returned normalised so that the largest is 1.

    Where the window holds a flip the moments are sharply determined; a spin about a
    stable axis with a small wobble constrains them only through the wobble's frequency,
    and ``moments_std`` (one standard deviation, from the Jacobian of the residuals at
    the solution, ``s^2 (J^T J)^{-1}`` with ``s^2`` the residual variance) says so.

    Parameters
    ----------
    t : array_like, shape (n,)
        Times (s), strictly increasing.
    omega : array_like, shape (n, 3)
        Measured angular velocity (rad/s) in the phone's axes.
    intervals : array_like of shape (k, 2), optional
        The free flights (start, end) in s to fit together, for example from
        :func:`free_flights`; by default the whole of ``t`` is one interval.
    fit_bias : bool, optional
        Fit a constant gyroscope bias (3 more parameters).
    fit_axes : bool, optional
        Fit the rotation between the principal axes and the phone's axes (3 more
        parameters), for a phone strapped to a racket or a book at an angle.

    Returns
    -------
    FreeRotationFit
        ``moments`` (3,) normalised, ``moments_std`` (3,), ``omega0`` (k, 3), ``bias``,
        ``bias_std``, ``axes`` (3, 3), ``residual_rms`` (rad/s), ``n_samples`` and
        ``predict(t, interval=0)``.

    Raises
    ------
    ValueError
        If an interval holds fewer samples than a fit of it alone has parameters.

    Examples
    --------
    >>> from thandle.euler import torque_free_exact
    >>> t = np.linspace(0.0, 1.0, 101)
    >>> omega = torque_free_exact([2.0, 1.5, 2.5], [0.4, 10.0, 0.4], t)
    >>> fit = fit_free_rotation(t, omega)
    >>> np.round(fit.moments, 6)                      # 2 : 1.5 : 2.5, the largest 1
    array([0.8, 0.6, 1. ])
    >>> fit.residual_rms < 1e-9
    True
    """
    times = increasing_times("t", t, min_size=2)
    w = real_array("omega", omega, shape=(times.size, 3))
    spans = (
        np.array([[times[0], times[-1]]]) if intervals is None else _intervals("intervals", intervals, times)
    )
    fit_bias = flag("fit_bias", fit_bias)
    fit_axes = flag("fit_axes", fit_axes)
    per_interval = 5 + 3 * fit_bias + 3 * fit_axes
    segments = []
    for i, (start, end) in enumerate(spans):
        inside = (times >= start) & (times <= end)
        if np.count_nonzero(inside) < per_interval:
            raise ValueError(
                f"intervals: interval {i} ({start!r} s to {end!r} s) holds {np.count_nonzero(inside)} "
                f"samples, fewer than the {per_interval} parameters of a fit of it alone"
            )
        segments.append((times[inside] - start, w[inside]))
    return _fit_free_rotation(segments, spans, fit_bias, fit_axes)


def _euler_coefficients_guess(segments) -> np.ndarray | None:
    """Moments (I1 = 1) from a linear fit of Euler's equations in the phone's axes,
    ``d w_1/dt = c_1 w_2 w_3`` and cyclic, with ``c_1 = (I_2 - I_3)/I_1`` ...; None if
    the estimate is not a positive set of moments."""
    products, rates = [], []
    for tau, w in segments:
        if tau.size < 3:
            continue
        rates.append(np.gradient(w, tau, axis=0))
        products.append(np.stack([w[:, 1] * w[:, 2], w[:, 2] * w[:, 0], w[:, 0] * w[:, 1]], axis=1))
    if not rates:
        return None
    p, r = np.concatenate(products), np.concatenate(rates)
    denominator = np.sum(p * p, axis=0)
    if np.any(denominator == 0):
        return None
    c = np.sum(p * r, axis=0) / denominator
    # c1 I1 - I2 + I3 = 0, I1 + c2 I2 - I3 = 0, -I1 + I2 + c3 I3 = 0: the null vector
    matrix = np.array([[c[0], -1.0, 1.0], [1.0, c[1], -1.0], [-1.0, 1.0, c[2]]])
    moments = np.linalg.svd(matrix)[2][-1]
    moments = moments * np.sign(moments[0])
    if not np.all(moments > 0):
        return None
    return moments / moments[0]


#: Most evaluations of the residuals in one run of least_squares (besides those of its
#: Jacobian): a fit that starts near its minimum takes 5 to 20; a spin without a flip, whose
#: minimum lies in a long flat valley, up to about 150.
_MAX_STEPS = 100

#: Starting moments (I1 = 1) where the linear estimate fails.
_STARTS = (np.array([1.0, 0.25, 1.25]),)


def _relabelling(axes: np.ndarray) -> tuple[list[int], np.ndarray]:
    """The order of the principal axes (columns of ``axes``) that makes axis k the one
    closest to the phone's axis k, and those axes pointing its way, as a proper rotation."""
    best = max(itertools.permutations(range(3)), key=lambda p: sum(abs(axes[j, p[j]]) for j in range(3)))
    order = list(best)
    signs = np.sign(axes[np.arange(3), order])
    signs[signs == 0] = 1.0
    relabelled = axes[:, order] * signs
    if np.linalg.det(relabelled) < 0:
        weakest = int(np.argmin(np.abs(axes[np.arange(3), order])))
        relabelled[:, weakest] *= -1.0
    return order, relabelled


def _starting_points(segments, fit_axes: bool) -> list[tuple[np.ndarray, np.ndarray]]:
    """(moments with I1 = 1, axes) to start the fit from."""
    if fit_axes:
        w = np.concatenate([w for _, w in segments])
        rate = np.concatenate([np.gradient(w, tau, axis=0) for tau, w in segments])
        values, vectors = np.linalg.eigh(_inertia_estimate(w, rate))
        if np.all(values > 0):
            order, axes = _relabelling(vectors)
            return [(values[order] / values[order][0], axes)]
    guess = _euler_coefficients_guess(segments)
    return [(guess if guess is not None else _STARTS[0], np.eye(3))]


def _noise_level(segments) -> float:
    """Standard deviation of the gyroscope's noise (rad/s), estimated from the third
    differences of the samples (variance 20 sigma^2 for white noise; a smooth signal adds
    little at a phone's rates), robustly by their median."""
    third = np.concatenate([np.diff(w, n=3, axis=0).ravel() for _, w in segments if w.shape[0] > 3])
    return float(np.median(np.abs(third))) / (0.6745 * math.sqrt(20.0)) if third.size else 0.0


def _grid_starts(model: _Model, omega_start: np.ndarray, axes: np.ndarray, best: int = 3) -> list[np.ndarray]:
    """The ``best`` moment ratios (I1 = 1) of a grid over log(I2/I1), log(I3/I1), those of
    real bodies only, by the misfit with omega0 taken from the first samples (phone axes)
    and the principal axes ``axes``."""
    principal = (omega_start.reshape(-1, 3) @ axes).ravel()
    logs = np.log(np.geomspace(0.1, 10.0, 15))
    scored = []
    for a, b in itertools.product(logs, logs):
        moments = np.exp([0.0, a, b])
        if np.any(2 * moments > moments.sum() * (1 + 1e-9)):  # the triangle inequality
            continue
        x = np.zeros(model.size)
        x[:2], x[2 : 2 + principal.size] = (a, b), principal
        if model.fit_axes:
            x[-3:] = Rotation.from_matrix(axes).as_rotvec()
        scored.append((float(np.sum(model.residuals(x) ** 2)), moments))
    scored.sort(key=lambda item: item[0])
    return [moments for _, moments in scored[:best]]


def _fit_from(model: _Model, moments: np.ndarray, axes: np.ndarray, omega_start: np.ndarray):
    """least_squares from ``moments`` (I1 = 1) and ``axes``: first omega0 alone, then everything."""
    x0 = np.zeros(model.size)
    x0[:2] = np.log(moments[1:])
    x0[2 : 2 + 3 * model.k] = (omega_start.reshape(-1, 3) @ axes).ravel()  # in the principal axes
    if model.fit_axes:
        x0[-3:] = Rotation.from_matrix(axes).as_rotvec()
    omega_part = slice(2, 2 + 3 * model.k)

    def omega_only(y: np.ndarray) -> np.ndarray:
        x = x0.copy()
        x[omega_part] = y
        return model.residuals(x)

    x0[omega_part] = least_squares(omega_only, x0[omega_part], method="lm", max_nfev=50 * model.k).x
    return least_squares(model.residuals, x0, method="lm", x_scale="jac", max_nfev=_MAX_STEPS)


def _fit_free_rotation(segments, spans, fit_bias, fit_axes) -> FreeRotationFit:
    model = _Model(segments, fit_bias, fit_axes)
    noise = _noise_level(segments)
    omega_start = np.concatenate([w[:2].mean(axis=0) for _, w in segments])  # phone axes
    best = None
    for moments, axes in _starting_points(segments, fit_axes):
        result = _fit_from(model, moments, axes, omega_start)
        if best is None or result.cost < best.cost:
            best = result
    if math.sqrt(2.0 * best.cost / best.fun.size) > 1.5 * noise:
        # far above the noise: a local minimum; start again from the best points of a grid
        axes = np.eye(3) if not fit_axes else Rotation.from_rotvec(best.x[-3:]).as_matrix()
        for moments in _grid_starts(model, omega_start, axes):
            result = _fit_from(model, moments, axes, omega_start)
            if result.cost < best.cost:
                best = result
    return _result(best, model, spans)


def _result(result, model: _Model, spans: np.ndarray) -> FreeRotationFit:
    moments, omega0, bias, axes = model.unpack(result.x)
    n_residuals = result.fun.size
    dof = max(n_residuals - model.size, 1)
    variance = 2.0 * result.cost / dof
    covariance = _covariance(result.jac, variance)
    largest = int(np.argmax(moments))
    normalised = moments / moments[largest]
    # d(normalised_i)/d(log I_j) = normalised_i (delta_ij - delta_j,largest), I_1 fixed
    gradient = np.diag(normalised) - np.outer(normalised, np.eye(3)[largest])
    gradient = gradient[:, 1:]
    block = covariance[:2, :2]
    if np.all(np.isfinite(block)):
        moments_std = np.sqrt(np.maximum(np.diag(gradient @ block @ gradient.T), 0.0))
    else:
        moments_std = np.where(np.arange(3) == largest, 0.0, np.inf)
    bias_std = np.zeros(3)
    if model.fit_bias:
        at = 2 + 3 * model.k
        bias_std = np.sqrt(np.maximum(np.diag(covariance)[at : at + 3], 0.0))
    omega0 = omega0 @ axes.T  # phone axes
    if model.fit_axes:
        order, axes = _relabelling(axes)
        normalised, moments_std = normalised[order], moments_std[order]
    return FreeRotationFit(
        moments=normalised,
        moments_std=moments_std,
        omega0=omega0,
        intervals=spans.copy(),
        bias=bias,
        bias_std=bias_std,
        axes=axes,
        residual_rms=math.sqrt(2.0 * result.cost / n_residuals),
        n_samples=n_residuals // 3,
        parameters=model.size,
    )


def _covariance(jacobian: np.ndarray, variance: float) -> np.ndarray:
    """``variance (J^T J)^{-1}`` by the SVD; directions the data do not constrain get inf."""
    _, singular, vt = np.linalg.svd(jacobian, full_matrices=False)
    tiny = singular <= np.finfo(float).eps * max(jacobian.shape) * singular[0]
    inverse = np.where(tiny, 0.0, 1.0 / np.where(tiny, 1.0, singular) ** 2)
    covariance = variance * (vt.T * inverse) @ vt
    if np.any(tiny):
        loose = np.any(np.abs(vt[tiny]) > 1e-8, axis=0)
        covariance[loose, :] = np.inf
        covariance[:, loose] = np.inf
    return covariance


# --------------------------------------------------------------------------------------
# a phone-sized box and a simulated recording


def box_moments(width, height, thickness) -> np.ndarray:
    """Principal moments of a uniform box about its centre, in the phone's axes, largest 1.

    x runs across the width, y along the height, z through the thickness, so
    ``I_x ∝ height^2 + thickness^2``, ``I_y ∝ width^2 + thickness^2``,
    ``I_z ∝ width^2 + height^2`` (each times mass/12).

    Parameters
    ----------
    width, height, thickness : float
        Edges of the box (any one length unit).

    Returns
    -------
    ndarray, shape (3,)
        ``(I_x, I_y, I_z) / I_z``.

    Examples
    --------
    >>> np.round(box_moments(0.071, 0.147, 0.008), 4)    # a phone: x is the intermediate axis
    array([0.8132, 0.1916, 1.    ])
    """
    a = positive_number("width", width)
    b = positive_number("height", height)
    c = positive_number("thickness", thickness)
    moments = np.array([b * b + c * c, a * a + c * c, a * a + b * b])
    return moments / moments.max()


def simulate_tosses(
    moments,
    omega0,
    flight_time,
    rate=100.0,
    noise=0.02,
    bias=(0.0, 0.0, 0.0),
    jitter=0.0,
    decay=0.0,
    throw=0.15,
    catch=0.05,
    rest=1.0,
    axes=None,
    saturation=None,
    seed=1,
) -> SimulatedTosses:
    r"""A gyroscope recording of tosses of a body, simulated from the exact solution.

    The recording alternates rest in the hand (a slow random wobble below 0.3 rad/s),
    the throw (the hand spins the phone up over ``throw`` s, ``omega`` rising as the
    square of the time, so the hand's torque is largest at the release), the free flight
    and the catch (``omega`` falls to the hand's over ``catch`` s). In flight the body
    obeys Euler's equations with a linear drag ``-decay omega``, solved exactly:
    ``omega(t) = e^{-decay t} w(s)`` with ``s = (1 - e^{-decay t})/decay`` and ``w`` the
    torque-free solution, since the drag-free equations are homogeneous of degree two.
    The gyroscope adds a constant ``bias``, Gaussian ``noise``, a sampling clock that
    jitters by ``jitter`` s (the times are recorded as sampled) and, if ``saturation`` is
    given, clips each component at that rate.

    Parameters
    ----------
    moments : array_like, shape (3,)
        Principal moments (any unit; only their ratios matter).
    omega0 : array_like, shape (k, 3)
        Angular velocity at each release (rad/s), in the principal axes.
    flight_time : array_like, shape (k,)
        Duration of each free flight (s).
    rate : float, optional
        Sampling rate (Hz).
    noise : float, optional
        Standard deviation of the gyroscope's noise (rad/s).
    bias : array_like, shape (3,), optional
        Constant gyroscope bias (rad/s).
    jitter : float, optional
        Standard deviation of the sampling times about the regular clock (s), at most
        a third of the sampling interval.
    decay : float, optional
        Rate of the slow decay of the spin by air drag (1/s).
    throw, catch, rest : float, optional
        Durations (s) of the throw, the catch and the rest before, between and after
        the tosses.
    axes : array_like, shape (3, 3), optional
        Rotation from the principal axes to the phone's axes (columns: the principal
        axes in phone components); the identity by default.
    saturation : float, optional
        Largest rate the gyroscope reports (rad/s); none by default.
    seed : int, optional
        Seed of the random numbers (positive), so the recording is reproducible.

    Returns
    -------
    SimulatedTosses
        ``recording``, the true ``flights`` (release, catch) in s and ``omega0`` at each
        release in the phone's axes.

    Examples
    --------
    >>> sim = simulate_tosses([1.0, 2.0, 2.5], [[0.2, 12.0, 0.2]], [0.6], seed=2)
    >>> sim.flights
    array([[1.15, 1.75]])
    >>> round(sim.recording.rate)
    100
    """
    inertia = principal_moments_array("moments", moments)
    releases = real_array("omega0", omega0)
    if releases.ndim == 1 and releases.size == 3:
        releases = releases[None, :]
    if releases.ndim != 2 or releases.shape[1] != 3:
        raise ValueError(f"omega0 must have shape (k, 3), one row per toss, got shape {releases.shape}")
    durations = positive_array("flight_time", flight_time)
    durations = np.atleast_1d(durations)
    if durations.shape != (releases.shape[0],):
        raise ValueError(
            f"flight_time must hold one duration per row of omega0 ({releases.shape[0]}), got {flight_time!r}"
        )
    rate = positive_number("rate", rate)
    noise = nonnegative_number("noise", noise)
    offset = real_array("bias", bias, shape=(3,))
    jitter = nonnegative_number("jitter", jitter)
    if jitter > 1.0 / (3.0 * rate):
        raise ValueError(f"jitter must be at most a third of the sampling interval 1/rate, got {jitter!r}")
    decay = nonnegative_number("decay", decay)
    throw = positive_number("throw", throw)
    catch = positive_number("catch", catch)
    rest = positive_number("rest", rest)
    if axes is None:
        rotation = np.eye(3)
    else:
        rotation = real_array("axes", axes, shape=(3, 3))
        if not (np.allclose(rotation.T @ rotation, np.eye(3), atol=1e-9) and np.linalg.det(rotation) > 0):
            raise ValueError(f"axes must be a rotation matrix (orthogonal, determinant 1), got {axes!r}")
    if saturation is not None:
        saturation = positive_number("saturation", saturation)
    seed = count("seed", seed)
    return _simulate(
        inertia, releases, durations, rate, noise, offset, jitter, decay, throw, catch, rest, rotation,
        saturation, seed,
    )  # fmt: skip


def _simulate(moments, releases, durations, rate, noise, bias, jitter, decay, throw, catch, rest, axes,
              saturation, seed) -> SimulatedTosses:  # fmt: skip
    rng = np.random.default_rng(seed)
    total = rest + np.sum(throw + durations + catch + rest)
    n = int(math.floor(total * rate)) + 1
    clock = np.arange(n) / rate
    times = clock + np.clip(rng.normal(0.0, jitter, n), -0.45 / rate, 0.45 / rate) if jitter else clock
    times = times - times[0]
    # the hand: a slow wobble, a few sinusoids per component (rad/s)
    amplitude = rng.uniform(0.03, 0.1, (3, 3))
    frequency = rng.uniform(0.3, 2.5, (3, 3))
    phase = rng.uniform(0.0, 2 * np.pi, (3, 3))

    def hand(at: np.ndarray) -> np.ndarray:
        return np.sum(
            amplitude[None] * np.sin(2 * np.pi * frequency[None] * at[:, None, None] + phase[None]), 2
        )

    truth = hand(times)
    flights, omega_release = [], []
    now = rest
    for w0, flight in zip(releases, durations):
        release, caught = now + throw, now + throw + flight
        w0_phone = axes @ w0
        up = (times >= now) & (times < release)
        s = ((times[up] - now) / throw) ** 2
        truth[up] = (1 - s)[:, None] * truth[up] + s[:, None] * w0_phone
        free = (times >= release) & (times < caught)
        elapsed = times[free] - release
        truth[free] = _drag_flight(moments, w0, elapsed, decay) @ axes.T
        w_end = _drag_flight(moments, w0, np.array([flight]), decay)[0] @ axes.T
        down = (times >= caught) & (times < caught + catch)
        g = (1 - (times[down] - caught) / catch) ** 2
        truth[down] = g[:, None] * w_end + (1 - g)[:, None] * truth[down]
        flights.append((release, caught))
        omega_release.append(w0_phone)
        now = caught + catch + rest
    measured = truth + bias + rng.normal(0.0, noise, truth.shape) if noise else truth + bias
    if saturation is not None:
        measured = np.clip(measured, -saturation, saturation)
    recording = Recording(times, measured, device="simulated phone")
    return SimulatedTosses(recording, np.array(flights), np.array(omega_release))


def _drag_flight(moments: np.ndarray, w0: np.ndarray, elapsed: np.ndarray, decay: float) -> np.ndarray:
    """Exact omega of a free body with linear drag ``-decay omega``, from ``w0`` (principal axes)."""
    if decay == 0.0:
        return torque_free_exact(moments, w0, elapsed)
    scale = np.exp(-decay * elapsed)
    return scale[:, None] * torque_free_exact(moments, w0, -np.expm1(-decay * elapsed) / decay)


#: The simulated phone of the book's example recording, with its edges (m) and its principal
#: moments, normalised like a fit's. Like a real phone it is not a uniform box: its I_y/I_z
#: is a little larger than the box's and its I_x/I_z a little smaller.
EXAMPLE_PHONE = {
    "width": 0.0716,
    "height": 0.1469,
    "thickness": 0.0078,
    "moments": np.array([0.795, 0.212, 1.0]),
}


def example_tosses(seed=1) -> SimulatedTosses:
    """The book's example recording: three tosses of :data:`EXAMPLE_PHONE` over a bed.

    The first toss spins the phone about x (across the screen, the intermediate axis) at
    15 rad/s, about two and a half turns per second, with a tip of a few per cent, so that
    it flips in the air; the second spins it about z (out of the screen, the largest
    moment), the third about y (along the phone, the smallest), both with a small wobble.
    The gyroscope samples at 100 Hz with 1 ms of clock jitter, 0.02 rad/s of noise and a
    bias of about 0.01 rad/s; the spin decays by air drag at 2 % per second. Everything
    else is :func:`simulate_tosses`.

    Parameters
    ----------
    seed : int, optional
        Seed of the noise (positive); the book's recording is ``seed=1``.

    Returns
    -------
    SimulatedTosses

    Examples
    --------
    >>> sim = example_tosses()
    >>> sim.flights.shape, sim.recording.device
    ((3, 2), 'simulated phone')
    """
    seed = count("seed", seed)
    releases = np.array([[15.0, 1.0, -0.5], [0.5, -0.4, 13.0], [-0.6, 16.0, 0.5]])  # rad/s
    return _simulate(
        EXAMPLE_PHONE["moments"], releases, np.array([0.9, 0.7, 0.7]), 100.0, 0.02,
        np.array([0.012, -0.008, 0.005]), 0.001, 0.02, 0.15, 0.05, 1.2, np.eye(3), None, seed,
    )  # fmt: skip
