"""QgsGeometry <-> shapely, and the output field definitions."""

from __future__ import annotations

from typing import Any, Sequence

import shapely
from qgis.core import QgsField, QgsFields, QgsGeometry, QgsLineString, QgsPoint, QgsWkbTypes
from qgis.PyQt.QtCore import QVariant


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


TRAIL_FIELDS: tuple[tuple[str, type], ...] = (
    ("trail_id", int), ("field_fid", int), ("pattern", str), ("kind", str),
    ("length_m", float), ("turns", int), ("turning_rad", float),
)

# The output contract of planmission (other tools read these layers: do not change).
SUBAREA_FIELDS = (("subarea_id", int), ("visit_order", int), ("area_m2", float), ("n_trails", int))
MISSION_TRAIL_FIELDS = (("trail_id", int), ("subarea_id", int), ("uav", int), ("seq", int), ("length_m", float))
UAV_PATH_FIELDS = (("subarea_id", int), ("uav", int), ("start_s", float), ("end_s", float), ("length_m", float),
                   ("spray_m", float))
CAR_ROUTE_FIELDS = (("leg", int), ("from_subarea", int), ("to_subarea", int), ("length_m", float))
STOP_FIELDS = (("subarea_id", int), ("kind", str), ("arrive_s", float), ("depart_s", float))

# The stage algorithms (partitionfarm, planuavpaths; routecar writes the planmission layers above).
PARTITION_SUBAREA_FIELDS = (("subarea_id", int), ("area_m2", float), ("perimeter_m", float), ("n_trails", int),
                            ("spray_m", float), ("max_radius_m", float))
PARTITION_STOP_FIELDS = (("subarea_id", int), ("kind", str))
STAGE_UAV_PATH_FIELDS = (("subarea_id", int), ("uav", int), ("length_m", float), ("spray_m", float),
                         ("transit_m", float))
