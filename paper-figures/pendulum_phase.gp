# Beyond the paper: the post-impact pendulum in the (theta_A, dtheta_A/dt) plane, with the separatrix of eq. (1).
# canvas: 800x600
# Data: pendulum_phase.csv from `dynlift figures`, columns series,t [s],theta [rad],thetadot [rad/s].
# Redraw by hand: gnuplot -e "set terminal pngcairo; set output 'a.png'" pendulum_phase.gp
if (!exists("datafile")) datafile = "pendulum_phase.csv"
set encoding utf8
set datafile separator ","
set datafile missing "nan"
set datafile columnheaders
# Rows of one series are picked by name; the others become NaN, which gnuplot skips.
is(s) = strcol(1) eq s

set title "Post-impact pendulum: phase plane of θ_A"
set xlabel "θ_A [deg]  (BA from the vertical, forward positive)"
set ylabel "dθ_A/dt [deg/s]"
set grid lc rgb "#eeeeee"
set xzeroaxis lc rgb "#888888"
set yzeroaxis lc rgb "#888888"
set key bottom left box opaque samplen 2
d = 180 / pi
th(s) = is(s) ? $3 * d : NaN
plot datafile using (th("separatrix_upper")):($4*d) with lines lw 1.5 lc rgb "#999999" title "separatrix, eq. (1)", \
     ''       using (th("separatrix_lower")):($4*d) with lines lw 1.5 lc rgb "#999999" notitle, \
     ''       using (th("printed")):($4*d) with lines lw 2.5 lc rgb "#d62728" title "mode printed", \
     ''       using (th("paper")):($4*d) with lines lw 2.5 lc rgb "#1f77b4" title "mode paper", \
     ''       using (th("exact")):($4*d) with lines lw 2.5 dt 2 lc rgb "#2ca02c" title "mode exact", \
     ''       using (is("paper") && $2 == 0 ? $3*d : NaN):($4*d) with points pt 7 ps 1.4 lc rgb "black" title "impact (φ_A, -ω_{pin})"
