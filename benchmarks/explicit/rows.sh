# Sourced by the explicit benchmarks: the rows of one run.
#
#   explicit_rows LABEL LOG OUT
#
# prints, per reported step of the run whose screen output is LOG and whose
# output folder is OUT, the CSV row
#   LABEL,t,leapfrog_steps,stable_step,coupling_share,gyrification_index,
#   min_J,max_relative_penetration,scaled_mass,contact_mass,cutbacks,wall_s
# (the wall time since the start, from the elapsed column of LOG).
explicit_rows_header="t,leapfrog_steps,stable_step,coupling_share,gyrification_index,min_J,max_relative_penetration,scaled_mass,contact_mass,cutbacks,wall_s"

explicit_rows() {
  _wall=$(mktemp)
  awk '
    /^step / { for (i = 1; i <= NF; ++i) if ($i ~ /^[0-9]+:[0-9][0-9]:[0-9][0-9]$/) {
                 split($i, h, ":"); print h[1] * 3600 + h[2] * 60 + h[3]; break } }' \
    "$2" > "$_wall"
  awk -F, -v a="$1" -v wall="$_wall" '
    FILENAME == ARGV[1] && FNR == 1 { for (i = 1; i <= NF; ++i) e[$i] = i; next }
    FILENAME == ARGV[1] { steps[FNR - 1] = $e["steps"]; dt[FNR - 1] = $e["stable_step"]; cs[FNR - 1] = $e["coupling_share"]
                          sm[FNR - 1] = $e["scaled_mass"]; cm[FNR - 1] = $e["contact_mass"]; cb[FNR - 1] = $e["cutbacks"]; next }
    FNR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
    $c["t"] + 0 > 0 { k++; getline w < wall
      print a "," $c["t"] "," steps[k] "," dt[k] "," cs[k] "," $c["gyrification_index"] "," \
            $c["min_J"] "," $c["max_relative_penetration"] "," sm[k] "," cm[k] "," cb[k] "," w }' \
    "$3/explicit.csv" "$3/statistics.csv"
  rm -f "$_wall"
}

# explicit_totals LOG OUT: "mesh_s,stepping_s,leapfrog_steps,cutbacks" of
# the run (the timer's mesh section, the rest of its total, and the sums
# of explicit.csv).
explicit_totals() {
  _mesh=$(awk '/^\| mesh / { gsub(/s/, "", $6); print $6 }' "$1")
  _total=$(awk '/Total wallclock/ { gsub(/s/, "", $9); print $9 }' "$1")
  printf '%s,%s,%s\n' "$_mesh" \
    "$(awk -v t="$_total" -v m="$_mesh" 'BEGIN { printf "%.1f", t - m }')" \
    "$(awk -F, 'NR > 1 { n += $2; c += $11 } END { print n "," c }' "$2/explicit.csv")"
}
