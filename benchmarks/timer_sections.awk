# The timer summary that sulcus prints at the end of a run (deal.II's
# TimerOutput table), as CSV lines "section,calls,seconds"; the whole run
# is the section "total" with 1 call. Used by the study scripts:
#   awk -F'|' -f benchmarks/timer_sections.awk log.txt
/Total wallclock time elapsed/ {
  t = $3; gsub(/[ s]/, "", t); print "total,1," t
}
NF == 6 && $3 ~ /^ *[0-9]+ *$/ {
  s = $2; gsub(/^ +| +$/, "", s)
  k = $3; gsub(/ /, "", k)
  t = $4; gsub(/[ s]/, "", t)
  print s "," k "," t
}
