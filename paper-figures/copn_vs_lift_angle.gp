# Beyond the paper: foot velocity and foot impulse of the impact against the lifting direction phi.
# canvas: 820x560
# Data: copn_vs_lift_angle.csv from `dynlift figures`, columns phi_deg [deg],v_B_across,v_B [m/s],J_B [N s],v_B_fixed_tf [m/s],J_B_fixed_tf [N s],t_f [s],phi_star_deg [deg].
# Redraw by hand: gnuplot -e "set terminal pngcairo; set output 'a.png'" copn_vs_lift_angle.gp
if (!exists("datafile")) datafile = "copn_vs_lift_angle.csv"
set encoding utf8
set datafile separator ","
set datafile missing "nan"
set datafile columnheaders
# Rows of one series are picked by name; the others become NaN, which gnuplot skips.
is(s) = strcol(1) eq s

set title "CoPn and the lifting direction: foot velocity and foot impulse against φ"
set xlabel "lifting direction φ [deg]"
set ylabel "foot velocity [m/s]"
set y2label "foot impulse [N s]"
set ytics nomirror
set y2tics
set grid lc rgb "#eeeeee"
set xzeroaxis lc rgb "#888888"
set key top right box opaque samplen 2 font ",10"
stats datafile using 3 nooutput
v_max = STATS_max
stats datafile using 4 nooutput
J_max = STATS_max
stats datafile using 8 nooutput
phi_star = STATS_max
# Both axes from -15 % to +105 % of their data, so that their zeros line up. (After the
# stats: stats itself obeys a y range.)
set yrange [-0.15 * v_max : 1.05 * v_max]
set y2range [-0.15 * J_max : 1.05 * J_max]
set arrow 1 from phi_star, graph 0 to phi_star, graph 1 nohead dt 3 lw 1.5 lc rgb "#444444"
set label 1 sprintf("φ* = %.2f°", phi_star) at phi_star, graph 0.05 offset char -1,0 right
plot datafile using 1:2 with lines lw 2 lc rgb "#9467bd" title "v_B · *x (signed), t_f = t_f*(φ)", \
     ''       using 1:3 with lines lw 2.5 lc rgb "#1f77b4" title "|v_B|, free impact, t_f = t_f*(φ)", \
     ''       using 1:4 axes x1y2 with lines lw 2.5 lc rgb "#d62728" title "|J_B|, pinned impact, t_f = t_f*(φ)", \
     ''       using 1:5 with lines lw 1.5 dt 2 lc rgb "#1f77b4" title "|v_B|, scenario t_f", \
     ''       using 1:6 axes x1y2 with lines lw 1.5 dt 2 lc rgb "#d62728" title "|J_B|, scenario t_f"
