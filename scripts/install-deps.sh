#!/usr/bin/env bash
# Installs the Debian 12 packages biotill builds and tests with. Idempotent:
# only missing packages are fetched. Run as root (or with sudo available).
set -euo pipefail
PKGS=(
  cmake make g++ pkg-config
  libopencv-dev        # imaging/: decode, threshold, morphology, Canny, contours
  libeigen3-dev        # curvefit/, doe/: QR/SVD least squares, Levenberg-Marquardt
  libcli11-dev         # cli/: option parsing with defaults in --help
  nlohmann-json3-dev   # JSON outputs and sidecars
  libfmt-dev           # formatting of equations and reports
  libgtest-dev         # tests/
  libbenchmark-dev     # bench/
  libplplot-dev plplot-driver-cairo  # plot/: scientific plots to PNG (pngcairo)
  libcgal-dev libassimp-dev  # geometry/: mesh checks, polygon triangulation (CGAL); STL/OBJ/PLY reading (assimp)
  libyaml-cpp-dev      # dem/: YAML simulation decks (line numbers in error messages)
  liggghts openmpi-bin # dem/: LIGGGHTS 3.8 runs of a deck (sim --engine liggghts, test_dem_liggghts, bench/liggghts_side_by_side.sh) under mpirun
)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PKGS[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
