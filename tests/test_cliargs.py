"""Every numeric option of every command line refuses NaN and infinity, naming the option."""

from __future__ import annotations

import pytest

from mjxbite import render, report, run
from mjxbite.head import __main__ as head_cli


@pytest.mark.parametrize(
    ("main", "argv", "flag"),
    [
        (head_cli.main, ["build", "--out", "x", "--young", "nan"], "--young"),
        (head_cli.main, ["build", "--out", "x", "--mouth", "0,nan,0"], "--mouth"),
        (run.main, ["--alpha", "nan"], "--alpha"),
        (render.main, ["--out", "x.png", "--force-scale", "inf"], "--force-scale"),
        (report.main, ["r.h5", "--out", "x", "--threshold", "nan"], "--threshold"),
    ],
)
def test_non_finite_numbers_are_refused(main, argv, flag, capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(argv)
    assert exit_info.value.code == 2
    err = capsys.readouterr().err
    assert f"argument {flag}" in err and "finite number" in err
