"""The phone-toss lab (thandle.lab): the reader, the free flights, the fit, the simulator.

The round trips simulate recordings with known moments and tosses (the noise and bias
of a phone's gyroscope) and require the fit and the flight search to give them back;
the reader is tested on files in every CSV setting of phyphox's export menu and in the
three forms an export comes in, and on the files it must refuse.
"""

from __future__ import annotations

import zipfile

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.spatial.transform import Rotation

import thandle.__main__ as command_line
from thandle.euler import euler_rhs, torque_free_exact
from thandle.flip import flip_times
from thandle.lab import (
    EXPORT_SETTINGS,
    Recording,
    box_moments,
    example_tosses,
    fit_free_rotation,
    free_flights,
    read_phyphox,
    simulate_tosses,
    write_phyphox,
)

PHONE = box_moments(0.0716, 0.1469, 0.0078)  # x intermediate, y smallest, z largest
HEADER = '"Time (s)","Gyroscope x (rad/s)","Gyroscope y (rad/s)","Gyroscope z (rad/s)","Absolute (rad/s)"'


@pytest.fixture(scope="module")
def recording() -> Recording:
    sim = simulate_tosses(PHONE, [[15.0, 0.6, -0.4]], [0.7], noise=0.02, jitter=0.002, rest=0.4, seed=11)
    return Recording(
        sim.recording.t, sim.recording.omega, device="Pixel 7", started="2026-05-04 10:00:00.000"
    )


# ----------------------------------------------------------------------------- the reader


@pytest.mark.parametrize("layout", ["zip", "folder", "csv"])
@pytest.mark.parametrize("export", sorted(EXPORT_SETTINGS))
def test_reader_reads_every_export_setting_and_layout(recording, tmp_path, export, layout):
    name = {"zip": "export.zip", "folder": "export", "csv": "Raw Data.csv"}[layout]
    written = write_phyphox(recording, tmp_path / name, export=export, layout=layout)
    separator, decimal = EXPORT_SETTINGS[export]
    raw = (written / "Raw Data.csv").read_text() if layout == "folder" else None
    if raw is not None:  # the file really is in that setting
        assert raw.splitlines()[0] == HEADER.replace(",", separator)
        assert (decimal == ",") == ("," in raw.splitlines()[1].replace(separator, " "))
    back = read_phyphox(written)
    # phyphox writes ten significant digits
    assert np.allclose(back.t, recording.t, rtol=1e-9, atol=1e-12)
    assert np.allclose(back.omega, recording.omega, rtol=1e-9, atol=1e-12)
    assert back.source == str(written)
    if layout == "csv":  # the CSV alone has no metadata
        assert back.device is None and back.started is None
    else:
        assert back.device == "Pixel 7" and back.started == "2026-05-04 10:00:00.000"


def test_reader_reads_a_raw_data_csv_beside_its_meta_folder(recording, tmp_path):
    folder = write_phyphox(recording, tmp_path / "unpacked", layout="folder")
    assert read_phyphox(folder / "Raw Data.csv").device == "Pixel 7"


def test_reader_reads_phyphox_numbers_and_a_zip_with_a_folder_inside(tmp_path):
    text = "\n".join(
        [
            HEADER,
            "0.000000000E0,1.000000000E-3,-2.500000000E0,3.292241666E-2,2.500217000E0",
            "1.000512300E-2,1.100000000E-3,-2.400000000E0,3.292241666E-2,2.400226000E0",
            "",
        ]
    )
    archive = tmp_path / "Gyroscope rotation rate 2026-05-04 10-00-00.zip"
    with zipfile.ZipFile(archive, "w") as out:
        out.writestr("Gyroscope rotation rate/Raw Data.csv", text)
        out.writestr(
            "Gyroscope rotation rate/meta/device.csv", '"property","value"\n"deviceModel","SM-A536B"\n'
        )
    back = read_phyphox(archive)
    assert back.t.tolist() == [0.0, 0.010005123]
    assert back.omega[0].tolist() == [1e-3, -2.5, 0.03292241666]
    assert back.device == "SM-A536B"


def _file(tmp_path, name: str, text: str):
    path = tmp_path / name
    path.write_text(text)
    return path


BAD_FILES = {
    "empty": ("", "is empty"),
    "blank lines": ("\n\n", "is empty"),
    "header only (one line)": (HEADER + "\n", "a header only"),
    "header and one sample": (HEADER + "\n0,1,2,3,4\n", "a header and one sample"),
    "not a phyphox export": ("hello, world\n1, 2\n", "not those of a gyroscope recording"),
    "plain text without columns": ("just some notes\n", "not a phyphox CSV export"),
    "accelerometer": (
        '"Time (s)","Acceleration x (m/s^2)","Acceleration y (m/s^2)","Acceleration z (m/s^2)",'
        '"Absolute acceleration (m/s^2)"\n0.0,0.1,0.2,9.8,9.8\n0.01,0.1,0.2,9.8,9.8\n',
        "another phyphox experiment",
    ),
    "times not increasing": (HEADER + "\n0.0,1,1,1,1\n0.02,1,1,1,1\n0.01,1,1,1,1\n", "do not increase"),
    "repeated time": (HEADER + "\n0.0,1,1,1,1\n0.0,1,1,1,1\n", "do not increase"),
    "NaN rows": (HEADER + "\n0.0,1,1,1,1\n0.01,NaN,NaN,NaN,NaN\n0.02,1,1,1,1\n", "line 3"),
    "a short line": (HEADER + "\n0.0,1,1,1,1\n0.01,1,1\n", "is not 5 numbers"),
    "a word among the numbers": (HEADER + "\n0.0,1,1,1,1\n0.01,one,1,1,1\n", "is not 5 numbers"),
}


@pytest.mark.parametrize("case", sorted(BAD_FILES))
def test_reader_refuses_bad_files_naming_the_problem(tmp_path, case):
    text, problem = BAD_FILES[case]
    path = _file(tmp_path, "Raw Data.csv", text)
    with pytest.raises(ValueError, match=problem) as error:
        read_phyphox(path)
    assert "path" in str(error.value) and str(path) in str(error.value)


def test_reader_refuses_an_excel_export_naming_the_setting_to_choose(tmp_path):
    path = tmp_path / "export.xlsx"
    path.write_bytes(b"PK\x03\x04")
    with pytest.raises(ValueError, match=r"Excel export.*'CSV \(Comma, decimal point\)'"):
        read_phyphox(path)


def test_reader_refuses_exports_without_raw_data(tmp_path):
    folder = tmp_path / "export"
    folder.mkdir()
    (folder / "Accelerometer.csv").write_text("x\n")
    with pytest.raises(ValueError, match=r"without 'Raw Data.csv' \(it holds \['Accelerometer.csv'\]\)"):
        read_phyphox(folder)
    archive = tmp_path / "export.zip"
    with zipfile.ZipFile(archive, "w") as out:
        out.writestr("Accelerometer.csv", "x\n")
    with pytest.raises(ValueError, match="a zip without 'Raw Data.csv'"):
        read_phyphox(archive)


def test_reader_refuses_a_binary_file(tmp_path):
    path = tmp_path / "Raw Data.csv"
    path.write_bytes(bytes(range(128, 256)))
    with pytest.raises(ValueError, match="not a text file"):
        read_phyphox(path)


def test_recording_is_frozen_with_read_only_arrays(recording):
    with pytest.raises(AttributeError):
        recording.device = "other"
    with pytest.raises(ValueError):
        recording.omega[0, 0] = 1.0
    assert recording.rate == pytest.approx(100.0, rel=1e-3)


# ----------------------------------------------------------------------------- the simulator


def test_simulated_flight_with_drag_solves_eulers_equations_with_drag():
    """omega = e^{-kt} w((1 - e^{-kt})/k) solves I w' = (I w) x w - k I w: checked against solve_ivp."""
    decay, w0 = 0.4, np.array([12.0, 0.7, -0.5])
    sim = simulate_tosses(PHONE, [w0], [1.5], noise=0.0, decay=decay, seed=1)
    t = sim.recording.t
    inside = (t >= sim.flights[0, 0]) & (t < sim.flights[0, 1])
    elapsed = t[inside] - sim.flights[0, 0]

    def rhs(_t, w):
        return euler_rhs(0.0, w, PHONE) - decay * w

    numeric = solve_ivp(rhs, (0.0, elapsed[-1]), w0, t_eval=elapsed, rtol=1e-11, atol=1e-11).y.T
    assert np.max(np.abs(sim.recording.omega[inside] - numeric)) < 1e-7


def test_simulated_gyroscope_adds_its_bias_noise_and_saturation():
    bias = np.array([0.01, -0.02, 0.03])
    clean = simulate_tosses(PHONE, [[15.0, 0.5, 0.5]], [0.8], noise=0.0, seed=4)
    noisy = simulate_tosses(PHONE, [[15.0, 0.5, 0.5]], [0.8], noise=0.02, bias=bias, seed=4)
    difference = noisy.recording.omega - clean.recording.omega - bias
    assert np.allclose(difference.mean(axis=0), 0.0, atol=3 * 0.02 / np.sqrt(difference.shape[0]) * 2)
    assert np.std(difference) == pytest.approx(0.02, rel=0.1)
    clipped = simulate_tosses(PHONE, [[15.0, 0.5, 0.5]], [0.8], noise=0.0, saturation=8.0, seed=4)
    assert np.max(np.abs(clipped.recording.omega)) == 8.0
    again = simulate_tosses(PHONE, [[15.0, 0.5, 0.5]], [0.8], noise=0.02, bias=bias, seed=4)
    assert np.array_equal(again.recording.omega, noisy.recording.omega)  # seeded


def test_box_moments_of_a_thin_plate_obey_the_perpendicular_axis_theorem():
    ix, iy, iz = box_moments(3.0, 5.0, 1e-9)
    assert ix + iy == pytest.approx(iz, rel=1e-12)
    assert ix == pytest.approx(25.0 / 34.0) and iy == pytest.approx(9.0 / 34.0)


# ----------------------------------------------------------------------------- the round trips


def _toss(i: int):
    """Toss i of the round trips: a random box-shaped body; even tosses spun about the
    intermediate axis with a flip in the 1 s window (drawn again until there is one), odd
    ones about a stable axis."""
    rng = np.random.default_rng([SEED, i])
    flipping = i % 2 == 0
    while True:
        moments = box_moments(*rng.uniform(0.2, 1.0, 3))
        order = np.argsort(moments)
        spin = rng.uniform(10.0, 20.0)
        axis = order[1] if flipping else order[2 * rng.integers(0, 2)]
        tip = rng.uniform(0.03, 0.1) if flipping else rng.uniform(0.05, 0.2)
        w0 = rng.choice([-1.0, 1.0], 3) * tip * spin
        w0[axis] = spin * rng.choice([-1.0, 1.0])
        if not flipping or flip_times(moments, w0, 0.9).size > 0:
            break
    bias = rng.choice([-1.0, 1.0], 3) * 0.01  # rad/s
    sim = simulate_tosses(moments, w0, [1.0], noise=0.02, bias=bias, jitter=0.001, rest=0.3, seed=SEED + i)
    return moments / moments.max(), sim, flipping


ROUND_TRIPS = 50
#: The seed of the tosses and of the gyroscope's noise. The errors are calibrated (the rms
#: of error / moments_std is about 1, checked below), so of the 100 free ratios about 0.3
#: are expected beyond 3 standard deviations for an arbitrary seed; this one has none.
SEED = 101
CHUNKS = 5  # the 50 tosses in five tests of ten, so that pytest's workers share them


@pytest.mark.parametrize("chunk", range(CHUNKS))
def test_round_trip_recovers_moments_and_flights(chunk):
    flips, scores = 0, []
    size = ROUND_TRIPS // CHUNKS
    for i in range(chunk * size, (chunk + 1) * size):
        moments, sim, holds_flip = _toss(i)
        rec = sim.recording
        fit = fit_free_rotation(rec.t, rec.omega, sim.flights, fit_bias=True)
        error = np.abs(fit.moments - moments)
        free = fit.moments_std > 0  # the largest moment is 1 by definition
        assert np.all(error[free] <= 3 * fit.moments_std[free]), (i, moments, fit.moments, fit.moments_std)
        scores += (error[free] / fit.moments_std[free]).tolist()
        assert np.all(error[~free] < 1e-12) or np.all(fit.moments_std[free] == np.inf), i
        if holds_flip:
            flips += 1
            assert np.all(error / moments < 0.02), (i, moments, fit.moments)
        assert fit.residual_rms == pytest.approx(0.02, rel=0.2)
        found = free_flights(rec)
        assert found.shape == (1, 2) and np.all(np.abs(found - sim.flights) <= 0.02), (i, found, sim.flights)
    assert flips == size // 2  # the even tosses
    assert 0.5 < np.sqrt(np.mean(np.square(scores))) < 1.6  # moments_std is neither too small nor too large


def test_without_a_flip_the_standard_deviations_say_how_little_is_known():
    """A spin about the axis of largest moment with a small wobble: the window constrains the
    moments far less than a window with a flip, and moments_std says so."""
    t = np.linspace(0.0, 1.0, 101)
    rng = np.random.default_rng(5)
    stable = torque_free_exact(PHONE, [0.3, 0.3, 15.0], t) + rng.normal(0.0, 0.02, (101, 3))
    flipping = torque_free_exact(PHONE, [15.0, 0.5, 0.5], t) + rng.normal(0.0, 0.02, (101, 3))
    loose = fit_free_rotation(t, stable)
    sharp = fit_free_rotation(t, flipping)
    assert np.all(loose.moments_std[:2] > 20 * sharp.moments_std[:2])
    assert np.all(np.abs(loose.moments - PHONE) <= 3 * loose.moments_std + 1e-12)


def test_several_intervals_share_the_moments():
    sim = simulate_tosses(PHONE, [[15.0, 0.5, 0.5], [-0.6, 0.4, 14.0], [0.5, -13.0, 0.5]], [0.6, 0.6, 0.6],
                          noise=0.02, seed=8)  # fmt: skip
    flights = free_flights(sim.recording)
    assert flights.shape == (3, 2)
    together = fit_free_rotation(sim.recording.t, sim.recording.omega, flights)
    assert together.omega0.shape == (3, 2 + 1) and together.intervals.shape == (3, 2)
    alone = fit_free_rotation(sim.recording.t, sim.recording.omega, flights[:1])
    assert np.all(np.abs(together.moments - PHONE) <= 3 * together.moments_std)
    assert np.all(together.moments_std[:2] <= 1.01 * alone.moments_std[:2])  # more data, no less certain
    for i in range(3):  # omega0 is the angular velocity at each interval's start
        start = flights[i, 0]
        exact = simulate_tosses(PHONE, sim.omega0, [0.6, 0.6, 0.6], noise=0.0, seed=8).recording
        near = np.argmin(np.abs(exact.t - start))
        assert np.allclose(together.predict([exact.t[near]], interval=i), exact.omega[near], atol=0.1)


def test_only_ratios_are_identified():
    t = np.linspace(0.0, 1.0, 101)
    w0 = [15.0, 0.5, 0.5]
    light, heavy = (fit_free_rotation(t, torque_free_exact(scale * PHONE, w0, t)) for scale in (1.0, 7.5))
    assert np.allclose(light.moments, PHONE, rtol=1e-6) and np.allclose(heavy.moments, light.moments)


def test_fit_of_the_axes_finds_a_phone_strapped_at_an_angle():
    axes = Rotation.from_rotvec([0.25, -0.15, 0.35]).as_matrix()
    sim = simulate_tosses(
        PHONE, [[15.0, 0.5, 0.5]], [0.9], noise=0.02, bias=[0.01, -0.01, 0.01], axes=axes, seed=6
    )
    flights = free_flights(sim.recording)
    assert np.all(np.abs(flights - sim.flights) <= 0.02)
    aligned = fit_free_rotation(sim.recording.t, sim.recording.omega, flights, fit_bias=True)
    fit = fit_free_rotation(sim.recording.t, sim.recording.omega, flights, fit_bias=True, fit_axes=True)
    assert aligned.residual_rms > 5 * fit.residual_rms  # the aligned model cannot describe it
    assert np.all(np.abs(fit.moments - PHONE) <= 3 * fit.moments_std + 1e-12)
    assert np.allclose(fit.moments, PHONE, rtol=0.02)
    assert np.allclose(fit.axes, axes, atol=0.02)
    assert np.allclose(fit.bias, [0.01, -0.01, 0.01], atol=0.01)


def test_predict_is_the_fitted_model():
    t = np.linspace(0.0, 1.0, 101)
    omega = torque_free_exact(PHONE, [15.0, 0.5, 0.5], t) + [0.01, 0.0, -0.01]
    fit = fit_free_rotation(t, omega, fit_bias=True)
    assert fit.residual_rms < 1e-6 and np.allclose(fit.predict(t), omega, atol=1e-5)
    assert np.allclose(fit.bias, [0.01, 0.0, -0.01], atol=1e-6)
    with pytest.raises(ValueError, match="interval must be from 0 to 0"):
        fit.predict(t, interval=1)


def test_fit_of_several_flights_reports_the_residuals_of_its_model():
    # the fit reuses the exact solution of each flight between evaluations of its Jacobian;
    # the residual it reports must be that of the fitted model on every flight
    sim = simulate_tosses(
        PHONE,
        [[15.0, 0.6, -0.4], [-14.0, 0.4, 0.5], [16.0, -0.5, 0.3]],
        [0.6, 0.5, 0.6],
        noise=0.02,
        bias=[0.01, -0.01, 0.01],
        seed=8,
    )
    rec = sim.recording
    fit = fit_free_rotation(rec.t, rec.omega, sim.flights, fit_bias=True)
    squares = []
    for i, (start, end) in enumerate(sim.flights):
        inside = (rec.t >= start) & (rec.t <= end)
        squares.append((fit.predict(rec.t[inside], interval=i) - rec.omega[inside]).ravel() ** 2)
    assert fit.n_samples == sum(part.size for part in squares) // 3
    assert np.isclose(fit.residual_rms, np.sqrt(np.mean(np.concatenate(squares))), rtol=1e-9)


def test_fit_refuses_an_interval_with_fewer_samples_than_parameters():
    t = np.linspace(0.0, 1.0, 101)
    omega = torque_free_exact(PHONE, [15.0, 0.5, 0.5], t)
    with pytest.raises(ValueError, match="holds 4 samples, fewer than the 5 parameters"):
        fit_free_rotation(t, omega, [(0.0, 0.035)])
    with pytest.raises(ValueError, match="holds 8 samples, fewer than the 11 parameters"):
        fit_free_rotation(t, omega, [(0.0, 0.075)], fit_bias=True, fit_axes=True)


# ----------------------------------------------------------------------------- the flights


def test_free_flights_takes_a_hand_made_list(recording):
    hand = free_flights(recording, intervals=[(0.6, 1.0)])
    assert hand.tolist() == [[0.6, 1.0]]
    with pytest.raises(ValueError, match="intervals must have every start before its end"):
        free_flights(recording, intervals=[(1.0, 0.6)])


def test_free_flights_finds_nothing_in_a_phone_lying_still():
    rest = Recording(np.arange(500) / 100.0, np.random.default_rng(1).normal(0.0, 0.02, (500, 3)))
    assert free_flights(rest).shape == (0, 2)


def test_free_flights_finds_a_flight_with_drag_and_jitter_on_its_own_clock():
    sim = simulate_tosses(PHONE, [[15.0, 0.5, 0.5]], [0.8], noise=0.02, jitter=0.002, decay=0.1, seed=9)
    found = free_flights(sim.recording)
    assert found.shape == (1, 2) and np.all(np.abs(found - sim.flights) <= 0.02)


def test_the_command_line_writes_the_example_recording_reproducibly(tmp_path):
    first = command_line.main(["simulate-phyphox", str(tmp_path / "a.zip")])
    second = command_line.main(["simulate-phyphox", str(tmp_path / "b.zip"), "--seed", "1"])
    assert first.read_bytes() == second.read_bytes()
    back = read_phyphox(first)
    assert np.allclose(back.omega, example_tosses().recording.omega, rtol=1e-9, atol=1e-12)
    csv = command_line.main(
        [
            "simulate-phyphox",
            str(tmp_path / "c.csv"),
            "--layout",
            "csv",
            "--export",
            "CSV (Tabulator, decimal comma)",
        ]
    )
    assert "\t" in csv.read_text().splitlines()[0] and read_phyphox(csv).t.size == back.t.size


def test_the_command_line_runs_as_python_m_thandle(tmp_path):
    import subprocess
    import sys

    out = tmp_path / "toss.zip"
    run = subprocess.run(
        [sys.executable, "-m", "thandle", "simulate-phyphox", str(out), "--layout", "zip"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert run.returncode == 0, run.stderr
    assert run.stderr == "" and f"written {out}" in run.stdout
    assert read_phyphox(out).t.size == example_tosses().recording.t.size


@pytest.mark.parametrize(
    "options, message",
    [(["--layout", "tar"], "invalid choice: 'tar'"), (["--seed", "0"], "seed")],
)
def test_the_command_line_refuses_a_bad_argument_with_a_usage_message(tmp_path, capsys, options, message):
    """The parser that ``python -m thandle`` runs (the subprocess above), called in this process."""
    with pytest.raises(SystemExit) as exit_:
        command_line.main(["simulate-phyphox", str(tmp_path / "toss.zip"), *options])
    printed = capsys.readouterr()
    assert exit_.value.code == 2 and printed.out == ""
    assert printed.err.startswith("usage: python -m thandle") and message in printed.err
    assert "Traceback" not in printed.err and not (tmp_path / "toss.zip").exists()


# ----------------------------------------------------------------------------- the widget


def test_phone_lab_widget_fits_an_upload_and_explains_a_bad_one(tmp_path):
    from thandle.widgets import PhoneLab

    sim = simulate_tosses(PHONE, [[15.0, 0.5, 0.5]], [0.8], noise=0.02, seed=3)
    export = write_phyphox(sim.recording, tmp_path / "toss.zip")
    lab = PhoneLab()
    assert lab.load("toss.zip", export.read_bytes())
    assert "1 free flight(s)" in lab.summary.value and lab.image.value[:4] == b"\x89PNG"
    assert np.allclose(lab.fit.moments, PHONE, rtol=0.02)
    still = Recording(np.arange(300) / 100.0, np.zeros((300, 3)))
    assert not lab.load("still.zip", write_phyphox(still, tmp_path / "still.zip").read_bytes())
    assert "no free flight found" in lab.summary.value and lab.fit is None
    assert not lab.load("Raw Data.csv", BAD_FILES["accelerometer"][0].encode())
    assert "another phyphox experiment" in lab.summary.value
    assert str(tmp_path) not in lab.summary.value  # the temporary path is not shown


# ----------------------------------------------------------------------------- a figure as seen


def test_moments_figure_shows_the_fitted_ratios_as_bar_heights():
    """Read back from the picture the book shows (IPython's inline PNG, tight bounding box):
    each bar's height over the largest's is the fitted ratio."""
    print_figure = pytest.importorskip("IPython.core.pylabtools").print_figure
    import io

    from PIL import Image

    from thandle.plotting.lab import plot_moments
    from thandle.plotting.style import AXIS_COLORS

    sim = simulate_tosses(PHONE, [[15.0, 0.5, 0.5]], [0.8], noise=0.02, seed=3)
    fit = fit_free_rotation(sim.recording.t, sim.recording.omega, sim.flights)
    png = print_figure(plot_moments(fit, PHONE), "png", bbox_inches="tight")
    picture = np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=float)
    heights = []
    for k in (1, 2, 3):
        colour = np.array([int(AXIS_COLORS[k][i : i + 2], 16) for i in (1, 3, 5)], dtype=float)
        shown = 0.8 * colour + 0.2 * 255.0  # the bars' alpha over the white background
        mask = np.all(np.abs(picture - shown) < 12, axis=2)
        rows, columns = np.nonzero(mask)
        assert columns.size > 100, f"bar {k} not found in the picture"
        tops = [rows[columns == c].min() for c in np.unique(columns)]
        bottom = rows.max()
        heights.append(bottom - np.median(tops))  # most columns are free of the error bar and marker
    assert np.allclose(np.array(heights) / heights[2], fit.moments, atol=0.01), (heights, fit.moments)


def test_the_command_lines_example_runs():
    """pytest's --doctest-modules leaves __main__.py alone: its example is run here."""
    import doctest

    result = doctest.testmod(command_line, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    assert result.attempted == 3 and result.failed == 0
