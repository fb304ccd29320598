# Shared start of the disk map benchmarks (sourced by disk_map_*/run.sh):
# arguments BUILD_DIR [DATA_DIR], a scratch folder, one BLAS thread, and
# field NAME < JSON, which prints the first number of that key.
set -eu
build=$1
data=${2:-$(dirname "$0")/../../../shared/data}
here=$(cd "$(dirname "$0")" && pwd)
morph="$build/sulcus-morph"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1
field() { grep -o "\"$1\":[-0-9.e]*" | head -n 1 | cut -d: -f2; }
