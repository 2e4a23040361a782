# Fig. 14 of Arisumi et al. (ICRA 2007): hand force on the box, region of (15)-(18) and the preliminary motion.
# canvas: 760x600
# Data: fig14_hand_force.csv from `dynlift figures`, columns series,t [s],f_hx,f_hz,df_hx,df_hz [N] (df: an arrow's
# extent, on the arrow rows only).
# Redraw by hand: gnuplot -e "set terminal pngcairo; set output 'a.png'" fig14_hand_force.gp
if (!exists("datafile")) datafile = "fig14_hand_force.csv"
set encoding utf8
set datafile separator ","
set datafile missing "nan"
set datafile columnheaders
# Rows of one series are picked by name; the others become NaN, which gnuplot skips.
is(s) = strcol(1) eq s

set title "Fig. 14 — hand force on the box during the preliminary motion"
set xlabel "f_{hx} [N]  (force of the hand on the box, forward)"
set ylabel "f_{hz} [N]  (up)"
set grid lc rgb "#eeeeee"
set key top right box opaque samplen 2
xy(s) = is(s) ? $3 : NaN
plot datafile using (xy("region")):4 with filledcurves closed fs solid 0.45 lc rgb "#e34a33" title "allowed by (15)–(18), τ_h = 0", \
     ''       using (xy("min_force")):4 with lines lw 1.5 dt 2 lc rgb "#555555" title "minimum-force split", \
     ''       using (xy("min_force_arrow")):4:5:6 with vectors head filled size screen 0.018,25 lw 1.5 lc rgb "#555555" notitle, \
     ''       using (xy("max_margin")):4 with lines lw 2.5 lc rgb "#1f3b73" title "max-margin split (paper's curve)", \
     ''       using (xy("max_margin_arrow")):4:5:6 with vectors head filled size screen 0.022,25 lw 2.5 lc rgb "#1f3b73" notitle, \
     ''       using (xy("start_max_margin")):4 with points pt 7 ps 1.6 lc rgb "#1f3b73" title "t = 0", \
     ''       using (xy("impact_max_margin")):4 with points pt 5 ps 1.6 lc rgb "#1f3b73" title "impact (t = t_f/2)", \
     ''       using (xy("start_min_force")):4 with points pt 7 ps 1.2 lc rgb "#555555" notitle, \
     ''       using (xy("impact_min_force")):4 with points pt 5 ps 1.2 lc rgb "#555555" notitle
