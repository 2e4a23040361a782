# Fig. 15 of Arisumi et al. (ICRA 2007): whole-system ZMP over time, support lines S_b, S_t, S_h and the impact.
# canvas: 860x540
# Data: fig15_zmp.csv from `dynlift figures`, columns t [s],phase,zmp_x,foot_cop_x,S_h,S_t,S_b [m],t_impact [s].
# Redraw by hand: gnuplot -e "set terminal pngcairo; set output 'a.png'" fig15_zmp.gp
if (!exists("datafile")) datafile = "fig15_zmp.csv"
set encoding utf8
set datafile separator ","
set datafile missing "nan"
set datafile columnheaders
# Rows of one series are picked by name; the others become NaN, which gnuplot skips.
is(s) = strcol(1) eq s

set title "Fig. 15 — whole-system ZMP through the lift"
set xlabel "time t [s]"
set ylabel "x [m]  (forward, B = foot centre)"
set grid lc rgb "#eeeeee"
set key outside bottom center horizontal samplen 2
stats datafile using 8 nooutput
t_imp = STATS_max
stats datafile using 7 nooutput
S_b = STATS_max
stats datafile using 6 nooutput
S_t = STATS_max
stats datafile using 5 nooutput
S_h = STATS_max
set yrange [S_h - 0.08 : S_b + 0.08]
set arrow 1 from t_imp, graph 0 to t_imp, graph 1 nohead dt 4 lw 1.5 lc rgb "#444444"
set label 1 "impact" at t_imp, graph 0.96 offset char 0.5,0 left
set label 2 "S_b" at graph 1, first S_b offset char 0.5,0 left
set label 3 "S_t" at graph 1, first S_t offset char 0.5,0 left
set label 4 "S_h" at graph 1, first S_h offset char 0.5,0 left
set rmargin 6
plot datafile using 1:7 with lines dt 2 lw 1.5 lc rgb "#888888" title "support lines S_b, S_t, S_h", \
     ''       using 1:6 with lines dt 2 lw 1.5 lc rgb "#888888" notitle, \
     ''       using 1:5 with lines dt 2 lw 1.5 lc rgb "#888888" notitle, \
     ''       using 1:4 with lines lw 1.2 lc rgb "#ff7f0e" title "foot's own CoP", \
     ''       using 1:3 with lines lw 2.5 lc rgb "#1f77b4" title "whole-system ZMP"
