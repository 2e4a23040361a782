# Beyond the paper: angular momentum delivered by the impact over eq. (1)'s L_B, against the finish time t_f.
# canvas: 800x560
# Data: finish_time.csv from `dynlift figures`, columns mode,t_f [s],L_B_pre,L_B [kg m^2/s],ratio,t_f_star [s].
# Redraw by hand: gnuplot -e "set terminal pngcairo; set output 'a.png'" finish_time.gp
if (!exists("datafile")) datafile = "finish_time.csv"
set encoding utf8
set datafile separator ","
set datafile missing "nan"
set datafile columnheaders
# Rows of one series are picked by name; the others become NaN, which gnuplot skips.
is(s) = strcol(1) eq s

set title "Finish time: angular momentum delivered against what eq. (1) asks"
set xlabel "finish time of the cam curve t_f [s]"
set ylabel "L_B(pre) / L_B"
set grid lc rgb "#eeeeee"
set key top right box opaque samplen 2
set arrow 1 from graph 0, first 1 to graph 1, first 1 nohead dt 2 lc rgb "#444444"
r(s) = is(s) ? $2 : NaN
star(s) = is(s) && $2 == $6 ? $2 : NaN
plot datafile using (r("paper")):5 with lines lw 2.5 lc rgb "#1f77b4" title "mode paper", \
     ''       using (r("printed")):5 with lines lw 2.5 lc rgb "#d62728" title "mode printed", \
     ''       using (star("paper")):5 with points pt 6 ps 2 lw 2 lc rgb "#1f77b4" title "t_f* (paper)", \
     ''       using (star("printed")):5 with points pt 6 ps 2 lw 2 lc rgb "#d62728" title "t_f* (printed)"
