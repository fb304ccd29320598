#!/bin/sh
# Fetches the public brain surfaces the parameter files and data tests use
# into DIR/yin2025 and checks their SHA-256 sums (SHA256SUMS here):
#
#   meshes/fetch.sh DIR            download the missing files, then check
#   meshes/fetch.sh --check DIR    only check what DIR/yin2025 holds
#
# Then point sulcus at them: export SULCUS_DATA_DIR=DIR. The files come from
# the data repository of Yin et al. (GitHub
# YinSifan0204/Comparative-brain-morphlogies, folder
# Brain_morphologies_data), each at a pinned commit; that repository states
# no licence, so they are fetched, never copied into this one (see
# README.md here). Exit codes: 0 all present and intact, 1 a file missing,
# changed or not downloadable, 2 bad usage.
set -u
here=$(cd "$(dirname "$0")" && pwd)
repo=https://raw.githubusercontent.com/YinSifan0204/Comparative-brain-morphlogies
# The newest commit that has all files but Ferret_P4.off, which was deleted
# from the repository after the commit that added it to the data folder.
head=452977a8239534f9c54129004fc441c2ff1c03e8
p4=8999c5addf6d2742dc45a8540ae034a2fe165b4c

check_only=no
if [ "${1:-}" = "--check" ]; then check_only=yes; shift; fi
if [ $# -ne 1 ]; then
  echo "usage: meshes/fetch.sh [--check] DIR" >&2
  exit 2
fi
dir=$1/yin2025

source_of() {
  case "$1" in
    Ferret_P4.off) echo "$repo/$p4/Brain_morphologies_data/$1" ;;
    *) echo "$repo/$head/Brain_morphologies_data/$1" ;;
  esac
}

download() {
  if command -v curl > /dev/null 2>&1; then
    curl -fsSL -o "$2" "$1"
  elif command -v wget > /dev/null 2>&1; then
    wget -q -O "$2" "$1"
  else
    echo "meshes/fetch.sh: neither curl nor wget is installed" >&2
    return 1
  fi
}

if [ "$check_only" = no ]; then
  mkdir -p "$dir" || exit 1
  for name in $(sed 's/.*yin2025\///' "$here/SHA256SUMS"); do
    [ -f "$dir/$name" ] && continue
    echo "fetching $name"
    if ! download "$(source_of "$name")" "$dir/$name.part"; then
      rm -f "$dir/$name.part"
      echo "meshes/fetch.sh: $name: cannot download $(source_of "$name")" >&2
      exit 1
    fi
    mv "$dir/$name.part" "$dir/$name"
  done
fi

# The check: every file present, each with its sum.
status=0
while read -r sum path; do
  file=$1/$path
  if [ ! -f "$file" ]; then
    echo "meshes/fetch.sh: $file: missing" >&2
    status=1
  elif [ "$(sha256sum "$file" | cut -d' ' -f1)" != "$sum" ]; then
    echo "meshes/fetch.sh: $file: its SHA-256 differs from SHA256SUMS" >&2
    status=1
  else
    echo "ok $path"
  fi
done < "$here/SHA256SUMS"
exit $status
