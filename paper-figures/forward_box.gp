# Beyond the paper: the box's trajectory in forward dynamics against the plan, and its base corners' heights.
# canvas: 860x640
# Data: forward_box.csv from `dynlift figures`, columns t [s],box_x,box_z [m],box_pitch_deg [deg],near_corner_mm,far_corner_mm [mm],plan_box_x,plan_box_z [m],t_impact [s].
# Redraw by hand: gnuplot -e "set terminal pngcairo; set output 'a.png'" forward_box.gp
if (!exists("datafile")) datafile = "forward_box.csv"
set encoding utf8
set datafile separator ","
set datafile missing "nan"
set datafile columnheaders
stats datafile using 9 nooutput
t_imp = STATS_max

set multiplot layout 2,1 title "Forward dynamics — the box"
set grid lc rgb "#eeeeee"
set key bottom right samplen 2
set arrow 1 from t_imp, graph 0 to t_imp, graph 1 nohead dt 4 lw 1.5 lc rgb "#444444"
set ylabel "CoM [m]"
set y2label "pitch [deg]"
set y2tics
set format x ""
plot datafile using 1:8 with lines lw 4 lc rgb "#bbbbbb" title "plan: z", \
     ''       using 1:7 with lines lw 4 lc rgb "#dddddd" title "plan: x", \
     ''       using 1:3 with lines lw 1.8 lc rgb "#1f77b4" title "measured: z", \
     ''       using 1:2 with lines lw 1.8 lc rgb "#2ca02c" title "measured: x", \
     ''       using 1:4 axes x1y2 with lines lw 1.2 dt 2 lc rgb "#9467bd" title "measured: pitch"
unset y2label
unset y2tics
set format x "%g"
set xlabel "time t [s]"
set ylabel "corner above the floor [mm]"
plot datafile using 1:5 with lines lw 1.8 lc rgb "#ff7f0e" title "near corner (edge 1)", \
     ''       using 1:6 with lines lw 1.8 lc rgb "#8c564b" title "far corner (edge 2)"
unset multiplot
