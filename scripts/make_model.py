"""Builds resources/models/coverage_mission.model3: partitionfarm -> planuavpaths -> routecar.

The model is made with QGIS's own model API (QgsProcessingModelAlgorithm and friends) and
saved with ``toFile``, so it is exactly what the graphical modeler would write. Run it after
changing a stage algorithm's parameters:

    source scripts/env.sh && .venv/bin/python scripts/make_model.py [--out PATH]

It prints the model's inputs and outputs.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

# Qt writes XML attributes in hash order: a fixed seed gives the same bytes on every run, so the
# committed model only changes when the model does.
os.environ.setdefault("QT_HASH_SEED", "0")

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "resources" / "models" / "coverage_mission.model3"

#: Fleet and car numbers the model asks for, passed on to every child that has them.
FLEET = ("NUM_UAVS", "SPEED", "SWATH_WIDTH", "SPRAY_TIME", "FLIGHT_TIME", "COMM_RADIUS", "TANK_VOLUME",
         "APPLICATION_RATE", "RESERVE", "ACCELERATION", "CLEARANCE")
CAR = ("CAR_SPEED", "SERVICE_TIME")
#: Solver knobs the model exposes (advanced), so a quick run can use small settings.
KNOBS = ("PARTITION_POPULATION", "PARTITION_ITERATIONS", "UAV_POPULATION", "UAV_ITERATIONS",
         "SOLVE_TIME_LIMIT_MS", "MIQP_TIME_LIMIT_S")


def start_qgis():
    """A headless QGIS with Processing and the coverageplanner provider (returned, keep it alive)."""
    from qgis.core import QgsApplication

    app = QgsApplication([], False)
    app.initQgis()
    sys.path.insert(0, "/usr/share/qgis/python/plugins")
    from processing.core.Processing import Processing

    Processing.initialize()
    sys.path.insert(0, str(ROOT))
    from coverage_planner.processing.provider import CoveragePlannerProvider

    reg = QgsApplication.processingRegistry()
    provider = reg.providerById("coverageplanner")
    if provider is None:
        provider = CoveragePlannerProvider()
        reg.addProvider(provider)
    return app, provider


def build_model():
    """The model (QgsProcessingModelAlgorithm); needs the coverageplanner provider registered."""
    from qgis.core import (
        QgsApplication,
        QgsProcessing,
        QgsProcessingModelAlgorithm,
        QgsProcessingModelChildAlgorithm,
        QgsProcessingModelChildParameterSource,
        QgsProcessingModelOutput,
        QgsProcessingModelParameter,
        QgsProcessingParameterDefinition,
        QgsProcessingParameterFeatureSource,
        QgsProcessingParameterNumber,
    )
    from qgis.PyQt.QtCore import QPointF

    from coverage_planner.processing.provider import MODEL_LABELS as LABEL

    reg = QgsApplication.processingRegistry()
    algs = {n: reg.algorithmById(f"coverageplanner:{n}") for n in ("partitionfarm", "planuavpaths", "routecar")}
    missing = [n for n, a in algs.items() if a is None]
    if missing:
        raise SystemExit(f"coverageplanner:{missing[0]} is not registered: is the provider loaded?")

    model = QgsProcessingModelAlgorithm("Coverage mission (stage by stage)", "Coverage planning", "coverageplanning")
    model.setHelpContent({
        "ALG_DESC": "The whole mission as three stages: partitionfarm cuts the farm into sub-areas (one battery "
                    "cycle of the fleet each), planuavpaths plans the trails and sorties of every sub-area from "
                    "the partition's car stop, routecar chooses the car's stops on the roads, its tour and the "
                    "timed mission. Open it in the modeler to look at or change a stage; planmission does the "
                    "same in one algorithm and also runs the coverage checks.",
        "ALG_CREATOR": "coverage_planner",
    })

    order: list[str] = []

    def add_input(definition, x, y):
        p = QgsProcessingModelParameter(definition.name())
        p.setPosition(QPointF(x, y))
        model.addModelParameter(definition, p)
        order.append(definition.name())

    poly, line, point = (QgsProcessing.SourceType.TypeVectorPolygon, QgsProcessing.SourceType.TypeVectorLine,
                         QgsProcessing.SourceType.TypeVectorPoint)
    add_input(QgsProcessingParameterFeatureSource("FIELDS", LABEL["FIELDS"], [poly]), 120, 60)
    add_input(QgsProcessingParameterFeatureSource("OBSTACLES", LABEL["OBSTACLES"], [poly], optional=True), 320, 60)
    add_input(QgsProcessingParameterFeatureSource("NO_FLY", LABEL["NO_FLY"], [poly], optional=True), 420, 20)
    add_input(QgsProcessingParameterFeatureSource("ROADS", LABEL["ROADS"], [line]), 520, 60)
    add_input(QgsProcessingParameterFeatureSource("DEPOT", LABEL["DEPOT"], [point], optional=True), 720, 60)
    # Numbers: the child's own definition (label, default, type), so model and algorithms agree.
    part_alg = algs["partitionfarm"]
    uav_alg = algs["planuavpaths"]
    car_alg = algs["routecar"]
    x = 920
    for name in FLEET + CAR + ("SEED",) + KNOBS:
        src = next(a for a in (part_alg, uav_alg, car_alg) if a.parameterDefinition(name) is not None)
        d = src.parameterDefinition(name)
        p = QgsProcessingParameterNumber(name, d.description(), d.dataType(), d.defaultValue())
        p.setMetadata(d.metadata())  # the decimals the dialog shows
        if name in KNOBS:
            p.setFlags(p.flags() | QgsProcessingParameterDefinition.Flag.FlagAdvanced)
        add_input(p, x, 60)
        x += 160
    model.setParameterOrder(order)  # the dialog asks for the layers first, as the stages do (else: by name)

    def child(alg, child_id, x, y, inputs, outputs):
        c = QgsProcessingModelChildAlgorithm(alg.id())
        c.setChildId(child_id)
        c.setDescription(alg.displayName())
        c.setPosition(QPointF(x, y))
        for d in alg.parameterDefinitions():
            name = d.name()
            if name in inputs:
                c.addParameterSources(name, [inputs[name]])
            elif name in FLEET + CAR + ("SEED",) + KNOBS:
                c.addParameterSources(name, [QgsProcessingModelChildParameterSource.fromModelParameter(name)])
            elif not d.isDestination() and d.defaultValue() is not None:
                # the algorithm's own default (e.g. the fitness weights): change it in the modeler
                c.addParameterSources(name, [QgsProcessingModelChildParameterSource.fromStaticValue(d.defaultValue())])
        outs = {}
        for out_name, (child_out, label) in outputs.items():
            o = QgsProcessingModelOutput(out_name, label)
            o.setChildId(child_id)
            o.setChildOutputName(child_out)
            o.setMandatory(False)
            outs[out_name] = o
        c.setModelOutputs(outs)
        model.addChildAlgorithm(c)
        return c

    def param(name):
        return QgsProcessingModelChildParameterSource.fromModelParameter(name)

    def output_of(child_id, name):
        return QgsProcessingModelChildParameterSource.fromChildOutput(child_id, name)

    child(part_alg, "partitionfarm", 320, 260,
          {"FIELDS": param("FIELDS"), "OBSTACLES": param("OBSTACLES"), "ROADS": param("ROADS"),
           "NO_FLY": param("NO_FLY")},
          {"SUBAREAS": ("SUBAREAS", LABEL["SUBAREAS"])})
    child(uav_alg, "planuavpaths", 520, 420,
          {"SUBAREAS": output_of("partitionfarm", "SUBAREAS"), "OBSTACLES": param("OBSTACLES"),
           "STOPS": output_of("partitionfarm", "STOPS"), "ROADS": param("ROADS"), "NO_FLY": param("NO_FLY")},
          {"TRAILS": ("TRAILS", LABEL["TRAILS"])})
    child(car_alg, "routecar", 720, 580,
          {"TRAILS": output_of("planuavpaths", "TRAILS"), "UAV_PATHS": output_of("planuavpaths", "UAV_PATHS"),
           "ROADS": param("ROADS"), "DEPOT": param("DEPOT"), "NO_FLY": param("NO_FLY")},
          {"UAV_PATHS": ("TIMED_UAV_PATHS", LABEL["TIMED_UAV_PATHS"]),
           "CAR_ROUTE": ("CAR_ROUTE", LABEL["CAR_ROUTE"]),
           "STOPS": ("STOPS", LABEL["STOPS"])})
    model.updateDestinationParameters()
    ok, errors = model.validate()
    if not ok:
        raise SystemExit("The model does not validate: " + "; ".join(errors))
    return model


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=OUT)
    args = ap.parse_args(argv)
    app, provider = start_qgis()  # noqa: F841  (keep both alive while the model is built)
    model = build_model()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    if not model.toFile(str(args.out)):
        print(f"could not write {args.out}", file=sys.stderr)
        return 1
    print(f"wrote {args.out}")
    print("inputs :", ", ".join(p.name() for p in model.parameterDefinitions()
                                if not p.isDestination()))
    print("outputs:", ", ".join(p.name() for p in model.destinationParameterDefinitions()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
