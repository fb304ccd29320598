#!/bin/sh
# meshes/fetch.sh --check against the data folder DIR: every file there
# must have its sum, and a changed copy must be caught and named.
#
#   checksums.sh FETCH_SH DIR
set -u
fetch=$1
data=$2
"$fetch" --check "$data" || { echo "FAIL: $data does not check"; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/yin2025"
cp "$data"/yin2025/* "$tmp/yin2025/"
chmod u+w "$tmp"/yin2025/*
printf 'x' >> "$tmp/yin2025/MacaqueR_G85.ply"
if "$fetch" --check "$tmp" > "$tmp/log" 2>&1; then
  echo "FAIL: a changed MacaqueR_G85.ply passed the check"
  exit 1
fi
grep -q "MacaqueR_G85.ply: its SHA-256 differs" "$tmp/log" ||
  { echo "FAIL: the changed file is not named"; cat "$tmp/log"; exit 1; }
echo "checksums: the data folder checks, a changed file is caught"
