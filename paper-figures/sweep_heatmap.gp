# `dynlift sweep`: how every grid point is classified.
# canvas: 800x600
# Data: sweep_heatmap.csv from `dynlift sweep`: columns x, y (the two swept keys; y is nan for a
# one-axis sweep), class (dynamic_lift | static_lift | infeasible), ... (see sweep.csv).
if (!exists("datafile")) datafile = "sweep_heatmap.csv"
set encoding utf8
set datafile separator ","
set datafile missing "nan"
stats datafile using 1 nooutput
xlab = system("head -1 '" . datafile . "' | cut -d, -f1")
ylab = system("head -1 '" . datafile . "' | cut -d, -f2")
cls(s) = (s eq "dynamic_lift") ? 2 : ((s eq "static_lift") ? 1 : 0)
set palette defined (0 "#d9d9d9", 1 "#6baed6", 2 "#31a354")
set cbrange [-0.5:2.5]
set cbtics ("neither" 0, "static" 1, "dynamic\nonly" 2)
set title "dynlift sweep: classification of every grid point"
set xlabel xlab
set ylabel ylab
set key off
set autoscale fix
plot datafile skip 1 using 1:(valid(2) ? $2 : 0):(cls(strcol(3))) with image pixels
