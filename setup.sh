#!/bin/sh
# Set up, build and run sulcus on a Debian 12 machine.
#
#   ./setup.sh run [FILE.prm]   install what is missing, build, run a scene
#                               (default: parameter_files/default.prm)
#   ./setup.sh test             install what is missing, build, run ctest
#   ./setup.sh build            install what is missing and build
#
# Idempotent: packages already installed are not touched, and the build
# folder (build/, or $SULCUS_BUILD_DIR) is reused.
set -eu

top=$(cd "$(dirname "$0")" && pwd)
build=${SULCUS_BUILD_DIR:-$top/build}
jobs=$(nproc 2>/dev/null || echo 2)
packages="libdeal.ii-dev libsuitesparse-dev libopenblas0-serial numdiff cmake make g++ gnuplot-nox ccache openmpi-bin hdf5-tools"

install_missing() {
  missing=""
  for p in $packages; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" ||
      missing="$missing $p"
  done
  if [ -n "$missing" ]; then
    echo "setup: installing$missing"
    sudo=""
    [ "$(id -u)" -eq 0 ] || sudo=sudo
    $sudo apt-get update -q
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends $missing
  fi
}

configure_and_build() {
  mkdir -p "$build"
  if [ ! -f "$build/CMakeCache.txt" ]; then
    cmake -S "$top" -B "$build" -DCMAKE_BUILD_TYPE=Release
  fi
  cmake --build "$build" -j "$jobs"
}

# Open MPI refuses to start as root unless told that it is intended
# (containers and CI run as root).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

command=${1:-run}
case "$command" in
  build)
    install_missing
    configure_and_build
    ;;
  run)
    install_missing
    configure_and_build
    prm=${2:-$top/parameter_files/default.prm}
    cd "$top"
    mpirun -np "$jobs" --oversubscribe "$build/sulcus" "$prm"
    ;;
  test)
    install_missing
    configure_and_build
    # Build the test executables first (two at a time), then run.
    cd "$build"
    ctest -j "$jobs" --output-on-failure
    ;;
  *)
    echo "usage: ./setup.sh run [FILE.prm] | test | build" >&2
    exit 2
    ;;
esac
