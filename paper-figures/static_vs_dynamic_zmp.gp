# Beyond the paper: ZMP of the static lifting attempt (Fig. 1(b)) against the dynamic lift.
# canvas: 860x560
# Data: static_vs_dynamic_zmp.csv from `dynlift figures`, columns series,t [s],zmp_x,foot_cop_x,S_h,S_t,S_b [m].
# Redraw by hand: gnuplot -e "set terminal pngcairo; set output 'a.png'" static_vs_dynamic_zmp.gp
if (!exists("datafile")) datafile = "static_vs_dynamic_zmp.csv"
set encoding utf8
set datafile separator ","
set datafile missing "nan"
set datafile columnheaders
# Rows of one series are picked by name; the others become NaN, which gnuplot skips.
is(s) = strcol(1) eq s

set title "Static attempt against the dynamic lift"
set xlabel "time t [s]"
set ylabel "x [m]  (forward, B = foot centre)"
set grid lc rgb "#eeeeee"
set key outside bottom center horizontal samplen 2 maxrows 2
stats datafile using 7 nooutput
S_b = STATS_max
stats datafile using 6 nooutput
S_t = STATS_max
stats datafile using 5 nooutput
S_h = STATS_max
set label 2 "S_b" at graph 1, first S_b offset char 0.5,0 left
set label 3 "S_t (toe)" at graph 1, first S_t offset char 0.5,0 left
set label 4 "S_h (heel)" at graph 1, first S_h offset char 0.5,0 left
set rmargin 11
set yrange [S_h - 0.04 : *]
set arrow 2 from graph 0, first S_b to graph 1, first S_b nohead dt 2 lc rgb "#888888"
set arrow 3 from graph 0, first S_t to graph 1, first S_t nohead dt 2 lc rgb "#888888"
set arrow 4 from graph 0, first S_h to graph 1, first S_h nohead dt 2 lc rgb "#888888"
t(s) = is(s) ? $2 : NaN
plot datafile using (t("static")):4 with lines lw 2.5 lc rgb "#ff7f0e" title "static: foot CoP", \
     ''       using (t("static")):3 with lines lw 2.5 dt 2 lc rgb "#d62728" title "static: whole-system ZMP (box lifted)", \
     ''       using (t("dynamic")):4 with lines lw 1.5 lc rgb "#9ecae1" title "dynamic: foot CoP", \
     ''       using (t("dynamic")):3 with lines lw 2.5 lc rgb "#1f77b4" title "dynamic: whole-system ZMP"
