# Beyond the paper: the heel's and the toe's normal force and height in forward dynamics (does the foot hop?).
# canvas: 860x640
# Data: forward_foot_contact.csv from `dynlift figures`, columns t [s],heel_normal,toe_normal [N],heel_height_mm,toe_height_mm [mm],t_impact [s].
# Redraw by hand: gnuplot -e "set terminal pngcairo; set output 'a.png'" forward_foot_contact.gp
if (!exists("datafile")) datafile = "forward_foot_contact.csv"
set encoding utf8
set datafile separator ","
set datafile missing "nan"
set datafile columnheaders
stats datafile using 6 nooutput
t_imp = STATS_max
# The height panel always shows the hop threshold, 1 mm.
stats datafile using 4 nooutput
h_max = STATS_max
h_min = STATS_min
stats datafile using 5 nooutput
h_max = STATS_max > h_max ? STATS_max : h_max
h_min = STATS_min < h_min ? STATS_min : h_min
h_max = h_max > 1.2 ? h_max : 1.2

set multiplot layout 2,1 title "Forward dynamics — heel and toe"
set grid lc rgb "#eeeeee"
set key top right samplen 2
set arrow 1 from t_imp, graph 0 to t_imp, graph 1 nohead dt 4 lw 1.5 lc rgb "#444444"
set ylabel "floor normal force [N]"
set format x ""
plot datafile using 1:2 with lines lw 1.8 lc rgb "#1f77b4" title "heel", \
     ''       using 1:3 with lines lw 1.8 lc rgb "#d62728" title "toe"
set format x "%g"
set xlabel "time t [s]"
set ylabel "height above the floor [mm]"
set yrange [h_min - 0.1 : h_max + 0.1]
set arrow 2 from graph 0, first 1 to graph 1, first 1 nohead dt 2 lc rgb "#888888"
set label 2 "hop threshold 1 mm" at graph 0.01, first 1 offset 0,0.6 left textcolor rgb "#666666"
plot datafile using 1:4 with lines lw 1.8 lc rgb "#1f77b4" title "heel", \
     ''       using 1:5 with lines lw 1.8 lc rgb "#d62728" title "toe"
unset multiplot
