# Environment for every QGIS run of the project (sourced by scripts/qgis_process, make, tests).
# Keeps QGIS's profile, temp and runtime files inside the project folder.
ROOT=${ROOT:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}
export QT_QPA_PLATFORM=${QT_QPA_PLATFORM:-offscreen}   # headless: no display needed
export PROJ_DATA=${PROJ_DATA:-/usr/share/proj}
export TMPDIR=$ROOT/.tmp
export XDG_RUNTIME_DIR=$ROOT/.xdg
export QGIS_CUSTOM_CONFIG_PATH=$ROOT/.qgis             # a private profile, not the user's
export QGIS_PLUGINPATH=$ROOT                            # the folder that contains coverage_planner/
export PYTHONPATH=$ROOT${PYTHONPATH:+:$PYTHONPATH}
mkdir -p "$TMPDIR" "$QGIS_CUSTOM_CONFIG_PATH"
mkdir -p -m 700 "$XDG_RUNTIME_DIR"
# venv/bin first on PATH: that is how qgis_process's embedded Python finds the venv's packages.
export VIRTUAL_ENV=$ROOT/.venv
export PATH=$VIRTUAL_ENV/bin:$PATH
