"""calc.fallback_fonts: installed fonts for what a figure's font lacks, and no cost where
it lacks nothing."""

from __future__ import annotations

import subprocess
import warnings
from io import BytesIO
from pathlib import Path
from typing import Any

import pytest
from conftest import CJK_FONT, PAPER_MOTOR, require_font, require_tool

from calc import fallback_fonts
from calc.files import matplotlib_folder
from calc.motorfile import load_motor


def _fc(*arguments: str) -> list[str]:
    """The lines of fontconfig's own answer (fc-list, fc-match), an independent one."""
    done = subprocess.run([require_tool(arguments[0]), *arguments[1:]], capture_output=True,
                          text=True, check=True)  # fmt: skip
    return [line.strip() for line in done.stdout.splitlines() if line.strip()]


def _drawn_warnings(figure: Any) -> list[str]:
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        figure.savefig(BytesIO(), format="png")
    return [str(warning.message) for warning in caught]


def test_a_latin_name_costs_no_font_lookup(monkeypatch: pytest.MonkeyPatch) -> None:
    """The paper motor's figures (κ, µ, v̄∞ besides ASCII) have every character in
    DejaVu Sans: fontconfig is not asked, and no text's fonts change, so the figures
    are the same as before (byte for byte, which the figure tests check)."""
    from calc.simulation_plots import simulation_figure, study_figure
    from calc.study import simulate_drive, study

    def asked(characters: str) -> list[tuple[str, int, str]]:
        raise AssertionError(f"fontconfig was asked for {characters!r}")

    monkeypatch.setattr(fallback_fonts, "installed_fonts_having", asked)
    motor = load_motor(PAPER_MOTOR)
    for figure in (
        simulation_figure(simulate_drive(motor, "continuous-slip-slip")),
        study_figure(study(motor, 5000.0, max_harmonics=2, two_sine=False)),
    ):
        texts = list(fallback_fonts._texts(figure))
        assert any(not text.get_text().isascii() for text in texts)
        assert {tuple(text.get_fontfamily()) for text in texts} == {("sans-serif",)}
        assert _drawn_warnings(figure) == []


def test_the_fonts_found_are_fontconfigs() -> None:
    """Each character from the first font in fontconfig's order for sans-serif that has
    it (fc-match -s, fc-list), a character no font has from none."""
    require_font()
    found = fallback_fonts.installed_fonts_having("A焦\U000f0041点")
    order = _fc("fc-match", "-s", "sans-serif", "--format=%{file}\n")
    having = {code: _fc("fc-list", f":charset={code}", "file") for code in ("41", "7126")}
    first = {
        char: next(file for file in order if f"{file}:" in having[code])
        for char, code in (("A", "41"), ("焦", "7126"))
    }
    assert first["A"] != first["焦"]  # DejaVu Sans has no Chinese
    assert found == [(first["A"], 0, "A"), (first["焦"], 0, "焦点")]


def test_a_font_installed_since_matplotlibs_font_list_was_built_is_found(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """matplotlib builds its font list once and keeps it: a font installed since is not
    in it (as on the build machine, whose list was older than its Chinese font). It is
    added, and a text of Chinese drawn in it, its Latin in DejaVu Sans."""
    cjk = require_font()
    matplotlib_folder()
    from matplotlib import font_manager
    from matplotlib.figure import Figure

    manager = font_manager.fontManager
    older = [entry for entry in manager.ttflist if Path(entry.fname).resolve() != cjk.resolve()]
    monkeypatch.setattr(manager, "ttflist", older)
    manager._findfont_cached.cache_clear()
    try:
        figure = Figure()
        title = figure.suptitle("焦点驱动: continuous slip-slip")
        label = figure.add_subplot().set_xlabel("t [µs]")
        fallback_fonts.add_fallback_fonts(figure)
        assert title.get_fontfamily() == ["sans-serif", CJK_FONT]
        assert label.get_fontfamily() == ["sans-serif"]
        assert _drawn_warnings(figure) == []
    finally:
        manager._findfont_cached.cache_clear()


def test_without_fontconfig_the_figures_font_alone_is_used(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """Where fontconfig cannot be loaded (no libfontconfig), nothing is looked for, and
    the line about the boxes says why."""
    from calc.cli.simulate import _boxes

    monkeypatch.setattr(fallback_fonts, "fontconfig", lambda: None)
    assert fallback_fonts.installed_fonts_having("焦") == []
    assert _boxes([("焦", "DejaVu Sans")]) == (
        "DejaVu Sans has no '焦' (U+7126), drawn as boxes (other installed fonts are found "
        "through fontconfig, which could not be loaded)"
    )


def test_the_fonts_tried_are_named_the_figures_first() -> None:
    """matplotlib names the fonts it tried in no fixed order: the line names the
    figure's font first, then the others in alphabetical order."""
    from calc.cli.simulate import _boxes

    said = _boxes([("\U000f0041", "Zeta Sans, DejaVu Sans"), ("\U000f0042", "Alpha Hei")])
    assert said.startswith("DejaVu Sans, Alpha Hei and Zeta Sans have no '\U000f0041\U000f0042'")
