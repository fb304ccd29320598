#!/bin/sh
# Left against mirrored right human 34-week hemispheres (registered on the
# three landmark sulci) and the same left hemisphere against the macaque
# G135 brain (position alignment: there are no shared landmarks): the pair
# of one brain must score as more alike, for s_p1, for the correlation r
# and for the distance between the SI distributions, and the gap is printed
# in standard deviations of the pair's own null distribution.
#
#   discrimination.sh SULCUS_MORPH DATA_DIR
morph="$1"
data="$2/yin2025"
here=$(cd "$(dirname "$0")" && pwd)
left="$data/Human_left_wk34_real.off"
"$morph" similarity "$left" "$data/Human_right_wk34_real.off" --mirror-b y \
  --landmarks-a "$here/input/human-wk34-left-landmarks.txt" \
  --landmarks-b "$here/input/human-wk34-right-landmarks.txt" --json > pair.json 2> /dev/null || exit $?
"$morph" similarity "$left" "$data/MacaqueR_G135.ply" --json > other.json 2> /dev/null || exit $?

# value FILE PATH: a number of the one-line JSON, PATH a list of keys such
# as "spin_test s_p1 z" (the first match of each key after the previous).
value() {
  tr ',{}' '\n\n\n' < "$1" | awk -v path="$2" '
    BEGIN { n = split(path, keys, " "); k = 1 }
    { line = $0; sub(/^"/, "", line) }
    index(line, keys[k] "\":") == 1 {
      if (k == n) { sub(/^[^:]*:/, "", line); print line; exit }
      k++
    }'
}
for index in s_p1 r; do
  a=$(value pair.json "$index"); b=$(value other.json "$index")
  za=$(value pair.json "spin_test $index z"); zb=$(value other.json "spin_test $index z")
  sd=$(value pair.json "spin_test $index null_sd")
  zl=$(value pair.json "landmark_null $index z")
  echo "$index $a $b $za $zb $zl $sd" | awk '{
    printf "%s: one brain %.3g (spin z %.2g, landmark-null z %.2g), human against macaque %.3g (spin z %.2g)\n", $1, $2, $4, $6, $3, $5
    printf "%s: one brain more alike: %s, by %.2g null sd\n", $1, ($2 > $3 ? "yes" : "no"), ($2 - $3) / $7
  }'
done
a=$(value pair.json distribution_distance); b=$(value other.json distribution_distance)
echo "$a $b" | awk '{
  printf "SI distribution distance: one brain %.3g, human against macaque %.3g\n", $1, $2
  printf "SI distribution distance: one brain more alike: %s, %.2g times closer\n", ($1 < $2 ? "yes" : "no"), $2 / $1
}'
