"""coverageplanner:exportmission — a checked plan as files QGroundControl, Mission Planner and
Google Earth load (issue 9).

The floor reads the planmission layers, converts them to WGS 84 lon/lat, and hands them to
``core/export.py`` (mission items, .plan, .waypoints, .fence); it writes GPX and KML with OGR's
GPX and LIBKML drivers. Every file is written into a temporary folder inside OUTPUT_FOLDER and
moved into place only when all are written.
"""

from __future__ import annotations

import datetime as _dt
import json
import math
import os
import shutil
import tempfile
import time
from pathlib import Path

from qgis.core import (
    QgsCoordinateReferenceSystem,
    QgsCoordinateTransform,
    QgsPointXY,
    QgsProcessing,
    QgsProcessingException,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterDateTime,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterFolderDestination,
    QgsWkbTypes,
)

from .base import CoveragePlannerAlgorithm
from .i18n import format_error, tr

WGS84 = "EPSG:4326"
UAV_PATH_NEEDS = ("subarea_id", "uav", "start_s", "end_s", "length_m")
TRAIL_NEEDS = ("trail_id", "subarea_id", "uav", "seq")
STOP_NEEDS = ("subarea_id", "kind")


# ---------------------------------------------------------------------------- time


def next_six_local(now: _dt.datetime | None = None) -> _dt.datetime:
    """The next 06:00 in the local time zone of the computer running QGIS (aware datetime)."""
    now = (now or _dt.datetime.now()).astimezone()
    six = now.replace(hour=6, minute=0, second=0, microsecond=0)
    if six <= now:
        six = (six + _dt.timedelta(days=1)).replace(hour=6)
        six = six.replace(tzinfo=None).astimezone()  # a DST change overnight: 06:00 in the new offset
    return six


def start_time(alg, parameters, context) -> _dt.datetime:
    v = parameters.get("START_TIME")
    if v is None or (isinstance(v, str) and not v.strip()):
        return next_six_local()
    qdt = alg.parameterAsDateTime(parameters, "START_TIME", context)
    if not qdt.isValid():
        raise QgsProcessingException(alg.tr(
            "START_TIME ({}) is not a date and time: give e.g. 2026-12-18T06:00:00 (local time), or leave it "
            "empty for the next 06:00.").format(v))
    return _dt.datetime.fromtimestamp(qdt.toMSecsSinceEpoch() / 1000.0, _dt.UTC).astimezone()


# ---------------------------------------------------------------------------- reading


def _transform(crs, context):
    return QgsCoordinateTransform(crs, QgsCoordinateReferenceSystem(WGS84), context.transformContext())


def _lonlat(tr, xy):
    out = []
    for x, y in xy:
        p = tr.transform(QgsPointXY(x, y))
        out.append((p.x(), p.y()))
    return tuple(out)


def no_fly_rings(features, crs, context) -> tuple[tuple[tuple[float, float], ...], ...]:
    """The outer rings (WGS 84 lon/lat) of NO_FLY polygons given as (fid, shapely geometry in ``crs``):
    the exclusion polygons of the geofences (those near a sortie's fence are kept)."""
    tr = _transform(crs, context)
    rings = []
    for _, g in features:
        if g is None or g.is_empty:
            continue
        for part in getattr(g, "geoms", [g]):
            if part.geom_type == "Polygon" and not part.is_empty:
                rings.append(_lonlat(tr, list(part.exterior.coords)[:-1]))
    return tuple(rings)


def _line_vertices(geom):
    """(x, y, m) of a LineString(M) geometry (a multi-line of one part is accepted), or None."""
    if geom is None or geom.isNull() or geom.isEmpty():
        return None
    g = geom.constGet()
    if QgsWkbTypes.isMultiType(g.wkbType()):
        if g.numGeometries() != 1:
            return None
        g = g.geometryN(0)
    has_m = QgsWkbTypes.hasM(g.wkbType())
    return [(g.xAt(i), g.yAt(i), g.mAt(i) if has_m else math.nan) for i in range(g.numPoints())]


def _source(alg, parameters, name, context, want, label, needs, optional=False):
    source = alg.parameterAsSource(parameters, name, context)
    if source is None:
        if optional:
            return None, None
        raise QgsProcessingException(alg.tr("{}: the layer could not be read.").format(name))
    layer = source.sourceName() or name
    gtype = QgsWkbTypes.geometryType(source.wkbType())
    if gtype != want:
        raise QgsProcessingException(alg.tr("{} ('{}') is not a {} layer: give planmission's {} layer.").format(
            name, layer, label, name))
    have = [f.name() for f in source.fields()]
    missing = [n for n in needs if n not in have]
    if missing:
        raise QgsProcessingException(alg.tr(
            "{} ('{}') lacks the field(s) {} of the planmission contract (it has: {}): give the {} layer "
            "planmission wrote.").format(name, layer, ", ".join(missing), ", ".join(have) or "none", name))
    if not source.sourceCrs().isValid():
        raise QgsProcessingException(alg.tr("{} ('{}') has no CRS: set the CRS planmission wrote it in.").format(
            name, layer))
    return source, layer


def _int(v, what):
    if v is None or (hasattr(v, "isNull") and v.isNull()):
        raise QgsProcessingException(tr("{} is empty.").format(what))
    return int(v)


def read_layers(alg, parameters, context):
    """The export inputs (core dataclasses, WGS 84) from the exportmission parameters."""
    from ..core.export import CarLegIn, SortieIn, StopIn, TrailIn

    src, name = _source(alg, parameters, "UAV_PATHS", context, QgsWkbTypes.GeometryType.LineGeometry, "line",
                        UAV_PATH_NEEDS)
    if not QgsWkbTypes.hasM(src.wkbType()):
        raise QgsProcessingException(alg.tr(
            "UAV_PATHS ('{}') has no M values (seconds since mission start at every vertex): give the UAV_PATHS "
            "layer planmission wrote (a LineStringM; a copy saved as plain LineString loses the times).").format(
            name))
    tr = _transform(src.sourceCrs(), context)
    sorties, speeds = [], []
    for f in src.getFeatures():
        what = f"UAV_PATHS ('{name}') feature {f.id()}"
        verts = _line_vertices(f.geometry())
        if verts is None:
            raise QgsProcessingException(alg.tr("{} has no single line geometry: give the UAV_PATHS planmission "
                                                "wrote (one line per sortie).").format(what))
        s = SortieIn(_int(f["subarea_id"], what + ": subarea_id"), _int(f["uav"], what + ": uav"),
                     _lonlat(tr, [(x, y) for x, y, _ in verts]), tuple(m for _, _, m in verts),
                     float(f["start_s"]) if f["start_s"] is not None else None,
                     float(f["end_s"]) if f["end_s"] is not None else None, f.id())
        sorties.append(s)
        try:
            if f.fields().indexOf("speed_mps") >= 0 and f["speed_mps"]:
                speeds.append(float(f["speed_mps"]))  # the cruise SPEED the plan was made with
            else:  # an older layer, planned at constant speed: length over duration is SPEED
                dur = float(f["end_s"]) - float(f["start_s"])
                if dur > 0 and f["length_m"]:
                    speeds.append(float(f["length_m"]) / dur)
        except (TypeError, ValueError, KeyError):
            pass
    tsrc, tname = _source(alg, parameters, "TRAILS", context, QgsWkbTypes.GeometryType.LineGeometry, "line",
                          TRAIL_NEEDS)
    tr = _transform(tsrc.sourceCrs(), context)
    trails = []
    for f in tsrc.getFeatures():
        what = f"TRAILS ('{tname}') feature {f.id()}"
        verts = _line_vertices(f.geometry())
        if verts is None:
            raise QgsProcessingException(alg.tr("{} has no single line geometry.").format(what))
        trails.append(TrailIn(_int(f["trail_id"], what + ": trail_id"), _int(f["subarea_id"], what + ": subarea_id"),
                              _int(f["uav"], what + ": uav"), _int(f["seq"], what + ": seq"),
                              _lonlat(tr, [(x, y) for x, y, _ in verts]), f.id()))
    stops = []
    ssrc, sname = _source(alg, parameters, "STOPS", context, QgsWkbTypes.GeometryType.PointGeometry, "point",
                          STOP_NEEDS, optional=True)
    if ssrc is not None:
        tr = _transform(ssrc.sourceCrs(), context)
        names = [x.name() for x in ssrc.fields()]
        for f in ssrc.getFeatures():
            g = f.geometry()
            if g is None or g.isEmpty():
                continue
            p = g.asPoint() if not g.isMultipart() else g.asMultiPoint()[0]
            (lon, lat), = _lonlat(tr, [(p.x(), p.y())])
            arr = f["arrive_s"] if "arrive_s" in names else None
            dep = f["depart_s"] if "depart_s" in names else None
            stops.append(StopIn(_int(f["subarea_id"], f"STOPS ('{sname}') feature {f.id()}: subarea_id"),
                                str(f["kind"]), (lon, lat), float(arr or 0.0), float(dep or 0.0)))
    legs = []
    csrc, cname = _source(alg, parameters, "CAR_ROUTE", context, QgsWkbTypes.GeometryType.LineGeometry, "line", (),
                          optional=True)
    if csrc is not None:
        if not QgsWkbTypes.hasM(csrc.wkbType()):
            raise QgsProcessingException(alg.tr(
                "CAR_ROUTE ('{}') has no M values (seconds since mission start): give the CAR_ROUTE planmission "
                "wrote, or leave CAR_ROUTE empty.").format(cname))
        tr = _transform(csrc.sourceCrs(), context)
        names = [x.name() for x in csrc.fields()]
        for f in csrc.getFeatures():
            verts = _line_vertices(f.geometry())
            if verts is None:
                continue
            legs.append(CarLegIn(_lonlat(tr, [(x, y) for x, y, _ in verts]), tuple(m for _, _, m in verts),
                                 int(f["leg"]) if "leg" in names and f["leg"] is not None else f.id()))
        legs.sort(key=lambda c: c.m[0] if c.m else 0.0)
    speed = sorted(speeds)[len(speeds) // 2] if speeds else 6.0
    return sorties, trails, stops, legs, speed


def inputs_from_rows(rows, crs, context):
    """The same inputs from planmission's core rows (input CRS), for its EXPORT_FOLDER."""
    from ..core.export import CarLegIn, SortieIn, StopIn, TrailIn

    tr = _transform(crs, context)
    sorties = [SortieIn(r.attributes["subarea_id"], r.attributes["uav"], _lonlat(tr, list(r.geometry.coords)),
                        tuple(r.m), r.attributes["start_s"], r.attributes["end_s"], k)
               for k, r in enumerate(rows["UAV_PATHS"], start=1)]
    trails = [TrailIn(r.attributes["trail_id"], r.attributes["subarea_id"], r.attributes["uav"], r.attributes["seq"],
                      _lonlat(tr, list(r.geometry.coords)), k) for k, r in enumerate(rows["TRAILS"], start=1)]
    stops = [StopIn(r.attributes["subarea_id"], r.attributes["kind"], _lonlat(tr, [(r.geometry.x, r.geometry.y)])[0],
                    r.attributes["arrive_s"], r.attributes["depart_s"]) for r in rows["STOPS"]]
    legs = [CarLegIn(_lonlat(tr, list(r.geometry.coords)), tuple(r.m), r.attributes["leg"]) for r in rows["CAR_ROUTE"]]
    return sorties, trails, stops, legs


# ---------------------------------------------------------------------------- the folder


def check_folder(folder: str, name: str = "OUTPUT_FOLDER") -> Path:
    """The output folder, created if missing; refuses one that cannot be written."""
    if not folder:
        raise QgsProcessingException(tr("{} is empty: give the folder to write the mission files into.").format(name))
    p = Path(folder)
    try:
        p.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise QgsProcessingException(tr(
            "{} ({}) cannot be created ({}): choose a folder you can write to.").format(
            name, folder, e.strerror)) from e
    if not p.is_dir() or not os.access(p, os.W_OK | os.X_OK):
        raise QgsProcessingException(tr(
            "{} ({}) cannot be written: choose a folder you can write to (e.g. in your home folder).").format(
            name, folder))
    return p


def check_existing(folder: Path, digest: str, overwrite: bool, name: str = "OUTPUT_FOLDER") -> list[Path]:
    """Our files already in ``folder`` (to replace). Those of a different plan are refused unless OVERWRITE."""
    from ..core.export import MANIFEST, is_export_file

    ours = sorted(q for q in folder.iterdir() if q.is_file() and is_export_file(q.name))
    if not ours or overwrite:
        return ours
    same = False
    try:
        same = json.loads((folder / MANIFEST).read_text(encoding="utf-8")).get("plan_digest") == digest
    except (OSError, ValueError, AttributeError):
        same = False
    if not same:
        shown = ", ".join(q.name for q in ours[:4]) + (" …" if len(ours) > 4 else "")
        raise QgsProcessingException(tr(
            "{} ({}) already holds the mission files of a different plan ({}): choose an empty folder, or set "
            "OVERWRITE to replace them.").format(name, folder, shown))
    return ours


def write_export(folder: Path, missions, sorties, legs, stops, start: _dt.datetime, *, overwrite: bool,
                 name: str = "OUTPUT_FOLDER", feedback=None):
    """Writes every file into a temporary folder inside ``folder``, then moves them into place."""
    from ..core.export import (
        MANIFEST,
        ExportSummary,
        fence_text,
        manifest_json,
        plan_digest,
        plan_json,
        sortie_files,
        waypoints_text,
    )

    digest = plan_digest(sorties)
    old = check_existing(folder, digest, overwrite, name)
    tmp = Path(tempfile.mkdtemp(prefix=".exportmission-", dir=folder))
    summary = ExportSummary(str(folder))
    try:
        for m in missions:
            key = (m.plan.sortie.subarea_id, m.plan.sortie.uav)
            plan_f, wp_f, fence_f = sortie_files(*key)
            (tmp / plan_f).write_text(json.dumps(plan_json(m), indent=4, allow_nan=False) + "\n", encoding="utf-8")
            (tmp / wp_f).write_text(waypoints_text(m), encoding="utf-8")
            (tmp / fence_f).write_text(fence_text(m), encoding="utf-8")
            summary.files[key] = [plan_f, wp_f, fence_f]
            summary.items[key] = len(m.items)
        write_gpx(tmp / "mission.gpx", missions, legs, stops, start)
        write_kml(tmp / "mission.kml", missions, legs, stops, start)
        (tmp / MANIFEST).write_text(manifest_json(digest, missions, start.isoformat()), encoding="utf-8")
        summary.mission_files = ["mission.gpx", "mission.kml", MANIFEST]
        new = {q.name for q in tmp.iterdir()}
        for q in old:
            if q.name not in new:
                q.unlink()
        for q in sorted(tmp.iterdir()):
            os.replace(q, folder / q.name)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    if feedback is not None:
        feedback.pushInfo(tr("Wrote {} files for {} sorties into {}.").format(
            sum(len(v) for v in summary.files.values()) + len(summary.mission_files), len(missions), folder))
    return summary


# ---------------------------------------------------------------------------- GPX and KML (OGR)


def _ogr():
    from osgeo import gdal, ogr, osr

    gdal.UseExceptions()
    srs = osr.SpatialReference()
    srs.ImportFromEPSG(4326)
    srs.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER)
    return ogr, srs


def _set_time(feature, field: str, when: _dt.datetime) -> None:
    u = when.astimezone(_dt.UTC)
    feature.SetField(field, u.year, u.month, u.day, u.hour, u.minute, u.second + u.microsecond / 1e6, 100)


def write_gpx(path: Path, missions, legs, stops, start: _dt.datetime) -> None:
    """One track per sortie (a time on every point: mission start + M), the car's track (one
    segment per leg) and the car stops as waypoints; OGR's GPX driver."""
    from ..core.export import sortie_altitudes

    ogr, srs = _ogr()
    ds = ogr.GetDriverByName("GPX").CreateDataSource(str(path), options=["GPX_USE_EXTENSIONS=NO"])
    if ds is None:
        raise QgsProcessingException(tr("GDAL could not create {}.").format(path))
    wl = ds.CreateLayer("waypoints", srs, ogr.wkbPoint)
    for st in stops:
        f = ogr.Feature(wl.GetLayerDefn())
        f.SetField("name", f"sub-area {st.subarea_id} {st.kind}")
        f.SetField("desc", f"car stop: arrives {st.arrive_s / 60:.1f} min, leaves {st.depart_s / 60:.1f} min")
        _set_time(f, "time", start + _dt.timedelta(seconds=st.arrive_s))
        f.SetGeometry(ogr.CreateGeometryFromWkt(f"POINT ({st.lonlat[0]:.10f} {st.lonlat[1]:.10f})"))
        wl.CreateFeature(f)
    tl = ds.CreateLayer("track_points", srs, ogr.wkbPoint)
    for k, m in enumerate(missions):
        s = m.plan.sortie
        alts = sortie_altitudes(m)
        for i, ((lon, lat), t) in enumerate(zip(s.lonlat, s.m)):
            f = ogr.Feature(tl.GetLayerDefn())
            f.SetField("track_fid", k)
            f.SetField("track_seg_id", 0)
            f.SetField("track_name", f"sub-area {s.subarea_id} UAV {s.uav}")
            f.SetField("desc", f"{alts[i]:g} m above take-off")
            _set_time(f, "time", start + _dt.timedelta(seconds=t))
            f.SetGeometry(ogr.CreateGeometryFromWkt(f"POINT ({lon:.10f} {lat:.10f})"))
            tl.CreateFeature(f)
    if legs:
        k = len(missions)
        for seg, leg in enumerate(legs):
            for (lon, lat), t in zip(leg.lonlat, leg.m):
                f = ogr.Feature(tl.GetLayerDefn())
                f.SetField("track_fid", k)
                f.SetField("track_seg_id", seg)
                f.SetField("track_name", "car")
                _set_time(f, "time", start + _dt.timedelta(seconds=t))
                f.SetGeometry(ogr.CreateGeometryFromWkt(f"POINT ({lon:.10f} {lat:.10f})"))
                tl.CreateFeature(f)
    ds = None  # noqa: F841 (closes and flushes the file)


SPRAY_PEN = "PEN(c:#00B000FF,w:4px)"
TRANSIT_PEN = "PEN(c:#FFA000FF,w:2px,p:\"4px 4px\")"
CAR_PEN = "PEN(c:#000000FF,w:3px)"


def _kml_folder(ds, name: str, srs, geometry_type, fields):
    """A KML folder (an OGR layer of the LIBKML driver) with the given fields."""
    from osgeo import ogr

    lyr = ds.CreateLayer(name, srs, geometry_type, options=["FOLDER=YES"])
    for n, t in fields:
        lyr.CreateField(ogr.FieldDefn(n, t))
    return lyr


def write_kml(path: Path, missions, legs, stops, start: _dt.datetime) -> None:
    """A folder per sub-area with its sorties (spraying green and thick, transit orange and thin;
    altitude relative to ground), a folder with the car route and one with the stops; OGR's
    LIBKML driver."""
    from ..core.export import sortie_pieces

    ogr, srs = _ogr()
    drv = ogr.GetDriverByName("LIBKML")
    if drv is None:
        raise QgsProcessingException(tr("GDAL has no LIBKML driver here: install GDAL with libkml to write KML."))
    ds = drv.CreateDataSource(str(path))
    fields = (("name", ogr.OFTString), ("description", ogr.OFTString), ("altitudeMode", ogr.OFTString),
              ("begin", ogr.OFTDateTime), ("end", ogr.OFTDateTime))
    by_sub: dict[int, list] = {}
    for m in missions:
        by_sub.setdefault(m.plan.sortie.subarea_id, []).append(m)
    for sid in sorted(by_sub):
        lyr = _kml_folder(ds, f"sub-area {sid}", srs, ogr.wkbLineString25D, fields)
        for m in by_sub[sid]:
            s = m.plan.sortie
            for piece in sortie_pieces(m):
                f = ogr.Feature(lyr.GetLayerDefn())
                kind = "spraying" if piece.spraying else "transit"
                f.SetField("name", f"UAV {s.uav} {kind}")
                f.SetField("description", f"sub-area {sid}, UAV {s.uav}: {kind} at {piece.altitude:g} m; files "
                           f"subarea_{sid}_uav_{s.uav}.plan / .waypoints / .fence")
                f.SetField("altitudeMode", "relativeToGround")
                f.SetStyleString(SPRAY_PEN if piece.spraying else TRANSIT_PEN)
                coords = ", ".join(f"{lon:.10f} {lat:.10f} {piece.altitude:g}" for lon, lat in piece.lonlat)
                f.SetGeometry(ogr.CreateGeometryFromWkt(f"LINESTRING Z ({coords})"))
                lyr.CreateFeature(f)
    if legs:
        lyr = _kml_folder(ds, "car route", srs, ogr.wkbLineString, fields)
        for leg in legs:
            if len(leg.lonlat) < 2:
                continue
            f = ogr.Feature(lyr.GetLayerDefn())
            f.SetField("name", f"car leg {leg.leg}")
            f.SetField("altitudeMode", "clampToGround")
            _set_time(f, "begin", start + _dt.timedelta(seconds=leg.m[0]))
            _set_time(f, "end", start + _dt.timedelta(seconds=leg.m[-1]))
            f.SetStyleString(CAR_PEN)
            coords = ", ".join(f"{lon:.10f} {lat:.10f}" for lon, lat in leg.lonlat)
            f.SetGeometry(ogr.CreateGeometryFromWkt(f"LINESTRING ({coords})"))
            lyr.CreateFeature(f)
    if stops:
        lyr = _kml_folder(ds, "car stops", srs, ogr.wkbPoint, fields)
        for st in stops:
            f = ogr.Feature(lyr.GetLayerDefn())
            f.SetField("name", f"sub-area {st.subarea_id} {st.kind}")
            f.SetField("description", f"car arrives {st.arrive_s / 60:.1f} min, leaves {st.depart_s / 60:.1f} min "
                       "after the mission start")
            f.SetField("altitudeMode", "clampToGround")
            f.SetGeometry(ogr.CreateGeometryFromWkt(f"POINT ({st.lonlat[0]:.10f} {st.lonlat[1]:.10f})"))
            lyr.CreateFeature(f)
    ds = None  # noqa: F841


# ---------------------------------------------------------------------------- the algorithm


def export_all(sorties, trails, stops, legs, settings, start, folder: Path, *, overwrite: bool,
               name: str = "OUTPUT_FOLDER", feedback=None, no_fly=()):
    """Checks, builds and writes every file; returns (summary, missions). ``no_fly``: NO_FLY outer rings
    (WGS 84 lon/lat); those near a sortie's fence become exclusion polygons of its geofence."""
    from ..core.export import build_missions, match_plan

    plans = match_plan(sorties, trails, stops)
    missions = build_missions(plans, settings, no_fly=no_fly)
    summary = write_export(folder, missions, sorties, legs, stops, start, overwrite=overwrite, name=name,
                           feedback=feedback)
    return summary, missions


class ExportMission(CoveragePlannerAlgorithm):
    NAME = "exportmission"
    DISPLAY = "Export the mission for ground stations (QGroundControl, Mission Planner, GPX, KML)"
    NEEDS = ("shapely",)
    FIRMWARES = ("ArduPilot", "PX4")

    def initAlgorithm(self, config=None):  # noqa: N802
        self.addParameter(QgsProcessingParameterFeatureSource(
            "UAV_PATHS", self.tr("UAV paths of a plan (planmission's UAV_PATHS, LineStringM)"),
            [QgsProcessing.SourceType.TypeVectorLine]))
        self.addParameter(QgsProcessingParameterFeatureSource(
            "TRAILS", self.tr("Trails of the same plan (planmission's TRAILS)"),
            [QgsProcessing.SourceType.TypeVectorLine]))
        self.addParameter(QgsProcessingParameterFeatureSource(
            "STOPS", self.tr("Car stops (planmission's STOPS): home, landing and rally points"),
            [QgsProcessing.SourceType.TypeVectorPoint], optional=True))
        self.addParameter(QgsProcessingParameterFeatureSource(
            "CAR_ROUTE", self.tr("Car route (planmission's CAR_ROUTE), for GPX and KML"),
            [QgsProcessing.SourceType.TypeVectorLine], optional=True))
        self.addParameter(QgsProcessingParameterFeatureSource(
            "NO_FLY", self.tr("No-fly areas (the plan's NO_FLY): exclusion polygons of the geofences"),
            [QgsProcessing.SourceType.TypeVectorPolygon], optional=True))
        self.add_number("SPRAY_ALTITUDE", "Spray altitude (m above the take-off point)", 3.0)
        self.add_number("TRANSIT_ALTITUDE", "Transit altitude (m above the take-off point; empty: the spray altitude)",
                        None, optional=True)
        self.addParameter(QgsProcessingParameterEnum(
            "FIRMWARE", self.tr("Autopilot firmware"), list(self.FIRMWARES), defaultValue=0))
        self.add_number("FENCE_MARGIN", "Geofence margin around the sub-area and its stops (m)", 20.0)
        self.addParameter(QgsProcessingParameterDateTime(
            "START_TIME", self.tr("Mission start (local time of this computer; empty: the next 06:00)"),
            optional=True))
        self.addParameter(QgsProcessingParameterBoolean(
            "OVERWRITE", self.tr("Replace another plan's mission files in the folder"), False))
        self.addParameter(QgsProcessingParameterFolderDestination(
            "OUTPUT_FOLDER", self.tr("Output folder")))

    def compute(self, parameters, context, feedback, progress):
        from ..core.export import ExportError

        t0 = time.perf_counter()
        settings = settings_from(self, parameters, context)
        start = start_time(self, parameters, context)
        sorties, trails, stops, legs, speed = read_layers(self, parameters, context)
        nf, nf_crs, _ = self.read_polygons(parameters, "NO_FLY", context, optional=True)
        rings = no_fly_rings(nf, nf_crs, context) if nf_crs is not None else ()
        import dataclasses

        settings = dataclasses.replace(settings, speed=round(speed, 3))
        folder = check_folder(self.parameterAsString(parameters, "OUTPUT_FOLDER", context))
        overwrite = self.parameterAsBool(parameters, "OVERWRITE", context)
        try:
            summary, missions = export_all(sorties, trails, stops, legs, settings, start, folder,
                                           overwrite=overwrite, feedback=feedback, no_fly=rings)
        except ExportError as e:
            raise QgsProcessingException(format_error(e)) from e
        items = [len(m.items) for m in missions]
        warn_items(missions, progress.warn)
        feedback.pushInfo(self.tr("{} sorties exported ({} firmware, spray {:g} m, transit {:g} m, cruise {:g} m/s); "
                                  "mission items per sortie {}–{}; mission start {}.").format(
            len(missions), settings.firmware, settings.spray_altitude, settings.transit, settings.speed,
            min(items), max(items), start.isoformat(timespec="minutes")))
        return {"OUTPUT_FOLDER": str(folder), "SORTIE_COUNT": len(missions),
                "EXPORT_TIME_S": round(time.perf_counter() - t0, 3),
                "FILE_COUNT": sum(len(v) for v in summary.files.values()) + len(summary.mission_files),
                "MAX_ITEMS": max(items)}


#: Mission items a flight controller without an SD card holds (ArduPilot on 16 KB of storage: about 700).
ITEMS_WARN = 700


def warn_items(missions, warn) -> None:
    big = [m for m in missions if len(m.items) > ITEMS_WARN]
    if big:
        worst = max(big, key=lambda m: len(m.items))
        warn(tr("{} sorties have more than {} mission items (most: {}, {}): a flight controller without an SD card "
                "may not hold them all; check that the upload completes (ArduPilot keeps missions on the SD card "
                "where it has one).").format(len(big), ITEMS_WARN, worst.name, len(worst.items)))


def settings_from(alg, parameters, context):
    from ..core.export import ExportError, ExportSettings, check_settings

    spray = alg.parameterAsDouble(parameters, "SPRAY_ALTITUDE", context)
    tv = parameters.get("TRANSIT_ALTITUDE")
    transit = None if tv is None or (isinstance(tv, str) and not tv.strip()) else \
        alg.parameterAsDouble(parameters, "TRANSIT_ALTITUDE", context)
    fw = ExportMission.FIRMWARES[alg.parameterAsEnum(parameters, "FIRMWARE", context)]
    s = ExportSettings(spray_altitude=spray, transit_altitude=transit, firmware=fw,
                       fence_margin=alg.parameterAsDouble(parameters, "FENCE_MARGIN", context))
    try:
        check_settings(s)
    except ExportError as e:
        raise QgsProcessingException(format_error(e)) from e
    return s


# ---------------------------------------------------------------------------- planmission's EXPORT_FOLDER


def add_export_folder_parameter(alg) -> None:
    p = QgsProcessingParameterFolderDestination(
        "EXPORT_FOLDER", alg.tr("Ground-station files"),
        None, True, False)
    alg.addParameter(p)


class PlanExport:
    """planmission's EXPORT_FOLDER: exportmission with its defaults (spray and transit 3 m, ArduPilot,
    fence margin 20 m, the next 06:00), from the plan's rows. The folder is checked before planning,
    the files are built before any layer is written, and moved into place after the layers."""

    def __init__(self, folder: Path):
        self.folder = folder
        self._args = None

    def sub_folder(self, name: str) -> PlanExport:
        """The export of one farm (FARM_FIELD) into ``name`` inside this folder, made when written."""
        return PlanExport(self.folder / name)

    @classmethod
    def from_parameters(cls, alg, parameters, context):
        v = parameters.get("EXPORT_FOLDER")
        if v is None or not str(v).strip():
            return None
        text = alg.parameterAsString(parameters, "EXPORT_FOLDER", context)
        return cls(check_folder(text, "EXPORT_FOLDER")) if text else None

    def prepare(self, rows, crs, context, speed: float, no_fly=()):
        from ..core.export import ExportError, ExportSettings, build_missions, match_plan, plan_digest, summary_of

        sorties, trails, stops, legs = inputs_from_rows(rows, crs, context)
        rings = no_fly_rings(no_fly, crs, context) if no_fly else ()
        try:
            missions = build_missions(match_plan(sorties, trails, stops), ExportSettings(speed=speed), no_fly=rings)
        except ExportError as e:
            raise QgsProcessingException(format_error(e)) from e
        if self.folder.is_dir():  # a farm's sub-folder is made only when written
            check_existing(self.folder, plan_digest(sorties), False, "EXPORT_FOLDER")
        self._args = (missions, sorties, legs, stops, next_six_local())
        self.missions = missions
        return summary_of(str(self.folder), missions)

    def __bool__(self) -> bool:
        return True

    def write(self, feedback) -> str:
        missions, sorties, legs, stops, start = self._args
        if feedback is not None:
            warn_items(missions, feedback.pushWarning)
        self.folder.mkdir(parents=True, exist_ok=True)
        write_export(self.folder, missions, sorties, legs, stops, start, overwrite=False, name="EXPORT_FOLDER",
                     feedback=feedback)
        return str(self.folder)
