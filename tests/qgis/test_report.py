"""planmission's REPORT (HTML) and REPORT_PDF: the print layout's maps, the timeline, the paper's tables."""

from __future__ import annotations

import re
from html import escape

import pytest
from qgis.core import QgsCoordinateReferenceSystem

from tests.farms import mini_farm

from .conftest import FARM

pytestmark = pytest.mark.qgis

FAST = {"PARTITION_POPULATION": 60, "PARTITION_ITERATIONS": 6, "UAV_POPULATION": 20, "UAV_ITERATIONS": 1,
        "MIQP_TIME_LIMIT_S": 10.0}


@pytest.fixture(scope="module")
def reports(run_alg, tmp_path_factory):
    tmp = tmp_path_factory.mktemp("report")
    # file paths, not layer objects: no QGIS layer may outlive QGIS (a segfault at exit)
    params = {**{k: str(FARM / f"{k.lower()}.geojson") for k in ("FIELDS", "OBSTACLES", "ROADS", "DEPOT")},
              "SEED": 3, **FAST,
              "UAV_PATHS": str(tmp / "uav_paths.gpkg"), "REPORT": str(tmp / "report.html"),
              "REPORT_PDF": str(tmp / "report.pdf")}
    res, fb = run_alg("planmission", params)
    return res, tmp


def test_html_report_has_the_layout_maps_the_timeline_and_the_papers_tables(reports):
    res, tmp = reports
    assert res["REPORT"] == str(tmp / "report.html")
    html = (tmp / "report.html").read_text(encoding="utf-8")
    n = res["SUBAREA_COUNT"]
    for heading in ("Summary", "Map", "Timeline", "Flight time per sub-area (the paper's Table III)",
                    "Flight between trails: GA, then the access-point MIQP (the paper's Table II)",
                    "Trail pattern: mitered offset (planned) vs zigzag (the paper's Table I)", "Sorties",
                    "Sub-area maps", "Car legs", "Plan checker"):
        assert f"<h2>{escape(heading)}</h2>" in html, heading
    assert html.count('src="data:image/png;base64,') == n + 1  # the whole plan, then one map per sub-area
    for sid in range(1, n + 1):
        assert f"Sub-area {sid} (visit " in html
    svg = re.search(r"<svg .*?</svg>", html, flags=re.S).group(0)
    assert all(f">UAV {u}<" in svg for u in range(1, 5)) and ">car<" in svg
    assert svg.count("<rect") >= res["SORTIE_COUNT"]  # a bar per sortie
    assert "all checks passed" in html and "<b>FAIL</b>" not in html


def test_pdf_report_is_the_layout_one_page_per_map_and_table_page(reports):
    res, tmp = reports
    data = (tmp / "report.pdf").read_bytes()
    assert data.startswith(b"%PDF")
    pages = len(re.findall(rb"/Type\s*/Page[^s]", data))
    assert pages == res["SUBAREA_COUNT"] + 6  # whole plan, sub-areas, timeline, 4 table pages
    assert res["REPORT_PDF"] == str(tmp / "report.pdf")


def test_layout_map_pages_have_legend_scale_bar_and_north_arrow(provider):
    from qgis.core import QgsLayoutItemLegend, QgsLayoutItemMap, QgsLayoutItemPicture, QgsLayoutItemScaleBar

    from coverage_planner.core.model import MissionSettings
    from coverage_planner.core.pipeline import mission_rows, plan_mission
    from coverage_planner.core.report import report_tables, timeline_svg
    from coverage_planner.processing.layout import ReportLayout
    from coverage_planner.processing.report import frame_crs

    fields, obstacles, roads, depot = mini_farm(4)
    settings = MissionSettings(partition_population=40, partition_iterations=3, uav_population=10,
                               uav_iterations=1, miqp_time_limit_s=5.0, seed=1)
    res = plan_mission(fields, obstacles, roads, depot, crs="EPSG:4326", settings=settings)
    rows = mission_rows(res)
    crs = QgsCoordinateReferenceSystem("EPSG:4326")
    warnings = []
    lay = ReportLayout(rows, crs, report_tables(res), timeline_svg(res), order=res.tour.order, title="Plan",
                       tr=str, map_crs=frame_crs(res), warn=warnings.append)
    try:
        items = lay.layout.items()
        maps = [i for i in items if isinstance(i, QgsLayoutItemMap)]
        assert len(maps) == len(res.partition.subareas) + 1 == len(lay.maps)
        for kind in (QgsLayoutItemLegend, QgsLayoutItemScaleBar):
            linked = [i.linkedMap() for i in items if isinstance(i, kind)]
            assert sorted(id(m) for m in linked) == sorted(id(m) for m in maps), kind
        north = [i for i in items if isinstance(i, QgsLayoutItemPicture) and "North" in i.picturePath()]
        assert len(north) == len(maps)
        assert all(m.crs().authid() == frame_crs(res).authid() and m.crs().mapUnits() == 0 for m in maps)  # metres
        assert all(m.layers() for m in maps)
        legend = next(i for i in items if isinstance(i, QgsLayoutItemLegend))
        names = [n.name() for n in legend.model().rootGroup().children()]
        assert names == ["Car stops", "Car route", "UAV paths", "Trails", "Sub-areas"]
        images = lay.map_images(dpi=30)
        assert len(images) == len(maps) and all(png.startswith(b"\x89PNG") for _, png in images)
        assert not warnings
    finally:
        lay.close()
