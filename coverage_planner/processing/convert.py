"""QgsGeometry <-> shapely, and the core's output contract (core/outputs.py) as QGIS types."""

from __future__ import annotations

from typing import Any, Sequence

import shapely
from qgis.core import QgsField, QgsFields, QgsGeometry, QgsLineString, QgsPoint, QgsWkbTypes
from qgis.PyQt.QtCore import QVariant

from ..core import outputs


def to_shapely(geom: QgsGeometry | None):
    """A shapely geometry (Z/M dropped, curves segmentized), or None for a null or empty geometry."""
    if geom is None or geom.isNull() or geom.isEmpty():
        return None
    if QgsWkbTypes.isCurvedType(geom.wkbType()):
        # GEOS has no arcs: 1° of arc per segment (a 100 m radius is then off by < 4 mm).
        geom = QgsGeometry(geom.constGet().segmentize())
    g = shapely.from_wkb(bytes(geom.asWkb()))
    return shapely.force_2d(g)


def from_shapely(geom) -> QgsGeometry:
    g = QgsGeometry()
    g.fromWkb(shapely.to_wkb(geom))
    return g


def linestring_m(xy: Sequence[tuple[float, float]], m: Sequence[float]) -> QgsGeometry:
    """A LineStringM: M carries seconds since mission start at each vertex."""
    line = QgsLineString([QgsPoint(x, y, m=mm) for (x, y), mm in zip(xy, m)])
    return QgsGeometry(line)


_TYPES = {int: QVariant.Int, float: QVariant.Double, str: QVariant.String}


def make_fields(spec: Sequence[tuple[str, type]]) -> QgsFields:
    fields = QgsFields()
    for name, typ in spec:
        if typ is int:
            fields.append(QgsField(name, QVariant.LongLong if name.endswith("_id") else QVariant.Int))
        else:
            fields.append(QgsField(name, _TYPES[typ]))
    return fields


def attribute_values(spec: Sequence[tuple[str, type]], attrs: dict[str, Any]) -> list[Any]:
    out = []
    for name, typ in spec:
        v = attrs.get(name)
        if v is None:
            out.append(None)
        elif typ is str:
            out.append(str(v))
        else:
            out.append(typ(v) if not isinstance(v, str) or typ is not int else v)
    return out


def wkb_type(layer: outputs.Layer):
    """The QGIS geometry type of an output layer of the core's contract."""
    return {
        outputs.GeometryKind.MULTIPOLYGON: QgsWkbTypes.Type.MultiPolygon,
        outputs.GeometryKind.LINESTRING: QgsWkbTypes.Type.LineString,
        outputs.GeometryKind.LINESTRING_M: QgsWkbTypes.Type.LineStringM,
        outputs.GeometryKind.POINT: QgsWkbTypes.Type.Point,
    }[layer.geometry]


# The output contract lives in core/outputs.py; these names are kept for older imports.
TRAIL_FIELDS = outputs.GENERATED_TRAILS.fields
SUBAREA_FIELDS = outputs.SUBAREAS.fields
MISSION_TRAIL_FIELDS = outputs.FLOWN_TRAILS.fields
UAV_PATH_FIELDS = outputs.TIMED_UAV_PATHS.fields
CAR_ROUTE_FIELDS = outputs.CAR_ROUTE.fields
STOP_FIELDS = outputs.STOPS.fields
PARTITION_SUBAREA_FIELDS = outputs.PARTITION_SUBAREAS.fields
PARTITION_STOP_FIELDS = outputs.PARTITION_STOPS.fields
STAGE_UAV_PATH_FIELDS = outputs.UAV_PATHS.fields
