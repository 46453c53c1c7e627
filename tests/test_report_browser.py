"""The HTML report in a real browser: headless Chromium opens ``index.html`` of a tiny report.

Skipped, with the reason, where no Chromium is installed (``.ci/run`` installs Debian's
``chromium``).
"""

from __future__ import annotations

import pytest

from browser import chromium_binary, open_page
from tcse_sumo.pipeline import estimate, evaluate, run_scenario
from tcse_sumo.report import write_report
from tcse_sumo.scenario import with_overrides

pytestmark = pytest.mark.skipif(
    chromium_binary() is None,
    reason="no Chromium on PATH (apt-get install chromium; .ci/run installs it)")


@pytest.fixture(scope="module")
def tiny_report(tmp_path_factory, paper_config):
    """A 15 s paper_road run: tcse in lockstep (newcomers without GNSS after 6 s, so some wake
    up) and dead reckoning offline, reported."""
    root = tmp_path_factory.mktemp("browser_report")
    run = root / "run"
    run_scenario(with_overrides(paper_config, {"gnss.until_s": 6.0}), run, method="tcse",
                 seconds=15.0, seed=2, skip_vehicles=2)
    estimate(run, run / "dr", method="dead-reckoning", seed=2)
    evaluate(run, run / "dr", skip_vehicles=2)
    return write_report(run, root / "report")


def test_every_image_loads_without_console_errors(tiny_report):
    page = open_page(tiny_report.index)
    pngs = sorted(p.name for p in tiny_report.figures if p.suffix == ".png")
    assert sorted(i["src"].rsplit("/", 1)[-1] for i in page.images) == pngs
    assert len(pngs) >= 4
    broken = [i["src"] for i in page.images if i["naturalWidth"] <= 0]
    assert broken == [], f"images that did not load: {broken}"
    assert page.errors == []


def test_wide_tables_scroll_inside_the_page(tiny_report):
    """In a narrow window the tables scroll in their own box; the page does not widen."""
    page = open_page(tiny_report.index, width=480)
    assert page.tables, "the report has no table"
    assert {t["overflowX"] for t in page.tables} <= {"auto", "scroll"}
    assert any(t["wider"] for t in page.tables), "no table is wider than 480 px: test moot"
    assert page.page_scroll_width <= page.window_width
    assert page.errors == []


def test_a_broken_image_is_caught(tiny_report, tmp_path):
    """The probe itself: a missing PNG shows as not loaded and as an error."""
    page_file = tiny_report.index.parent / "broken.html"
    page_file.write_text('<!DOCTYPE html><html><head><meta charset="utf-8"></head><body>'
                         '<img src="figures/missing.png" alt="x"></body></html>')
    try:
        page = open_page(page_file)
    finally:
        page_file.unlink()
    assert [i["naturalWidth"] for i in page.images] == [0]
    assert any("missing.png" in e for e in page.errors)
