# `dynlift sweep` along one axis: how every point is classified, and its smallest margin.
# canvas: 800x560
# Data: sweep_line.csv from `dynlift sweep`: columns x (the swept key), y (nan), class
# (dynamic_lift | static_lift | infeasible), ..., min_margin (column 11), ... (see sweep.csv).
if (!exists("datafile")) datafile = "sweep_line.csv"
set encoding utf8
set datafile separator ","
set datafile missing "nan"
xlab = system("head -1 '" . datafile . "' | cut -d, -f1")
cls(s) = (s eq "dynamic_lift") ? 2 : ((s eq "static_lift") ? 1 : 0)
# The margin is drawn only where the design exists; a sweep without one still draws the classes.
stats datafile skip 1 using 11 nooutput
has_margin = exists("STATS_records") ? (STATS_records > 0) : 0
set title "dynlift sweep: the class of every point and its smallest margin of (15)-(20)"
set xlabel xlab
set yrange [-0.3:2.3]
set ytics ("neither" 0, "static" 1, "dynamic\nonly" 2) nomirror
set ylabel "class"
set key top right box opaque
set grid xtics
set offsets graph 0.02, graph 0.02, 0, 0
if (has_margin) {
  set y2tics
  set y2label "smallest normalised margin of (15)-(20)"
  plot datafile skip 1 using 1:(cls(strcol(3))) with steps lw 2 lc rgb "#31a354" title "class", \
       '' skip 1 using 1:11 axes x1y2 with linespoints pt 7 ps 0.5 lc rgb "#3182bd" title "smallest margin"
} else {
  plot datafile skip 1 using 1:(cls(strcol(3))) with steps lw 2 lc rgb "#31a354" title "class"
}
