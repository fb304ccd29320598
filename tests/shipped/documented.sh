#!/bin/sh
# Every parameter sulcus declares carries its documentation: in the
# listing of --print-parameters each "set" line follows a comment. Prints
# the undocumented entries and fails if there are any.
#
#   documented.sh SULCUS
"$1" --print-parameters > listing.prm 2>&1 || { cat listing.prm; exit 1; }
awk '/^ *set / { if (previous !~ /^ *#/) { print "undocumented: " $0; bad = 1 } }
     { previous = $0 }
     END { exit bad }' listing.prm
