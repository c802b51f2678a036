"""`python -m littledog.cases --plot DIR` on a small table written like the CLI's."""

import csv

import pytest

from littledog import cases

COLUMNS = ["t", "measuring"] + [
    f"{p}_{a}" for p in ("com_des", "com", "swing_des", "swing") for a in "xyz"
]
COLUMNS += ["zmp_x", "zmp_y", "margin", "roll", "pitch", "yaw", "limited"]
COLUMNS += [f"{leg}_{k}" for leg in ("FL", "FR", "HL", "HR") for k in ("x", "y", "contact")]


def write_fixture(directory):
    (directory / "series").mkdir()
    with (directory / "cases.csv").open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["case", "controller", "rms_error_m", "fell", "fall_time_s"])
        for case in (1, 2, 3, 4):
            for c in cases.CONTROLLERS:
                w.writerow([case, c, "0.001", "false", "nan"])
    feet = {"FL": (0.07, 0.07), "FR": (0.07, -0.07), "HL": (-0.07, 0.07), "HR": (-0.07, -0.07)}
    for case in (1, 2, 3, 4):
        for c in cases.CONTROLLERS:
            with (directory / "series" / f"case{case}_{c}.csv").open("w", newline="") as f:
                w = csv.DictWriter(f, COLUMNS)
                w.writeheader()
                for k in range(20):
                    row = dict.fromkeys(COLUMNS, 0.01 * k)
                    row["measuring"] = int(k > 5)
                    for leg, (x, y) in feet.items():
                        row[f"{leg}_x"], row[f"{leg}_y"], row[f"{leg}_contact"] = x, y, 1
                    w.writerow(row)


def test_plot_writes_every_figure(tmp_path):
    write_fixture(tmp_path)
    assert cases.main(["--plot", str(tmp_path)]) == 0
    for name in ["case1.png", "case2.png", "case3.png", "case4.png", "case2_zmp.png"]:
        assert (tmp_path / name).stat().st_size > 10_000


def test_plot_without_table_is_a_clear_error(tmp_path):
    with pytest.raises(SystemExit):
        cases.main(["--plot", str(tmp_path)])


def test_plot_draws_a_replay_beside_the_controllers(tmp_path):
    write_fixture(tmp_path)
    with (tmp_path / "cases.csv").open("a", newline="") as f:
        w = csv.writer(f)
        for case in (1, 2, 3, 4):
            w.writerow([case, "hybrid_replay", "0.002", "false", "nan"])
    for case in (1, 2, 3, 4):
        src = tmp_path / "series" / f"case{case}_hybrid.csv"
        (tmp_path / "series" / f"case{case}_hybrid_replay.csv").write_text(src.read_text())
    assert cases.runs_of(cases.load_table(tmp_path / "cases.csv")) == [
        *cases.CONTROLLERS,
        "hybrid_replay",
    ]
    assert cases.main(["--plot", str(tmp_path)]) == 0
    assert (tmp_path / "case1.png").stat().st_size > 10_000


def test_markdown_converts_units_and_marks_falls(tmp_path, capsys):
    columns = [
        "case",
        "controller",
        "rms_error_m",
        "com_rms_error_m",
        "fell",
        "fall_time_s",
        "max_zmp_com_m",
        "min_stability_margin_m",
        "max_slip_m",
        "body_rotation_rms_rad",
        "limit_activations",
        "speed_limited_steps",
        "measured_s",
    ]
    rows = [
        [
            "1",
            "hybrid",
            "0.001234",
            "0.001",
            "false",
            "nan",
            "0.0121",
            "-0.0035",
            "0.0025",
            "0.0174533",
            "7",
            "0",
            "2.0",
        ],
        [
            "2",
            "single_leg",
            "nan",
            "nan",
            "true",
            "2.54",
            "nan",
            "nan",
            "0.114",
            "nan",
            "0",
            "0",
            "0.0",
        ],
    ]
    with (tmp_path / "cases.csv").open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(columns)
        w.writerows(rows)
    assert cases.main(["--markdown", str(tmp_path)]) == 0
    lines = capsys.readouterr().out.strip().splitlines()
    assert lines[2] == "| 1 | hybrid | 1.23 | no | 12.1 | −3.5 | 2.5 | 1.00 | 7 |"
    assert lines[3] == "| 2 | single_leg | – | at 2.5 s | – | – | 114.0 | – | 0 |"
