# Beyond the paper: Fig. 15 in forward dynamics, the ZMP measured from the floor contacts against the plan's.
# canvas: 860x540
# Data: forward_zmp.csv from `dynlift figures`, columns series,t [s],x [m],S_h,S_t,S_b [m],t_impact [s].
# Series: measured (all four contacts), measured_foot (heel and toe), planned (`dynlift simulate`).
# Redraw by hand: gnuplot -e "set terminal pngcairo; set output 'a.png'" forward_zmp.gp
if (!exists("datafile")) datafile = "forward_zmp.csv"
set encoding utf8
set datafile separator ","
set datafile missing "nan"
set datafile columnheaders
# Rows of one series are picked by name; the others become NaN, which gnuplot skips.
is(s) = strcol(1) eq s

set title "Forward dynamics — measured ZMP against the plan's"
set xlabel "time t [s]"
set ylabel "x [m]  (forward, B = foot centre)"
set grid lc rgb "#eeeeee"
set key outside bottom center horizontal samplen 2
stats datafile using 7 nooutput
t_imp = STATS_max
stats datafile using 6 nooutput
S_b = STATS_max
stats datafile using 5 nooutput
S_t = STATS_max
stats datafile using 4 nooutput
S_h = STATS_max
set yrange [S_h - 0.08 : S_b + 0.08]
set arrow 1 from t_imp, graph 0 to t_imp, graph 1 nohead dt 4 lw 1.5 lc rgb "#444444"
set label 1 "arm lock" at t_imp, graph 0.96 offset char 0.5,0 left
set label 2 "S_b" at graph 1, first S_b offset char 0.5,0 left
set label 3 "S_t" at graph 1, first S_t offset char 0.5,0 left
set label 4 "S_h" at graph 1, first S_h offset char 0.5,0 left
set arrow 2 from graph 0, first S_b to graph 1, first S_b nohead dt 2 lc rgb "#888888"
set arrow 3 from graph 0, first S_t to graph 1, first S_t nohead dt 2 lc rgb "#888888"
set arrow 4 from graph 0, first S_h to graph 1, first S_h nohead dt 2 lc rgb "#888888"
set rmargin 6
plot datafile using 2:(is("planned") ? $3 : NaN) with lines lw 4 lc rgb "#bbbbbb" title "planned ZMP (prescribed simulate)", \
     ''       using 2:(is("measured_foot") ? $3 : NaN) with lines lw 1.2 lc rgb "#ff7f0e" title "measured: foot's own CoP", \
     ''       using 2:(is("measured") ? $3 : NaN) with lines lw 2 lc rgb "#1f77b4" title "measured: whole-system ZMP"
