#!/bin/bash
# The Python reader (python/spudsim) against real results files, which its pytest fixtures make with the
# spudsim executable given as $1 (ctest passes $<TARGET_FILE:spudsim>). Debian's python3-h5py,
# python3-numpy and python3-pytest under /usr/bin/python3 (another python3 may come first on PATH);
# libxdmf3 for test_xdmf.py (Kitware's Xdmf3 library reads results.xdmf; skipped without it).
set -euo pipefail
[ $# -eq 1 ] || { echo "usage: $0 SPUDSIM_EXECUTABLE" >&2; exit 2; }
export SPUDSIM_EXECUTABLE="$(realpath "$1")"
cd "$(dirname "$0")/../.."
# -p no:cacheprovider: no .pytest_cache in the source tree; bytecode kept out of it too.
PYTHONDONTWRITEBYTECODE=1 exec /usr/bin/python3 -m pytest -q -p no:cacheprovider python/tests
