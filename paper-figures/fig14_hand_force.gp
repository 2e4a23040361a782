# Fig. 14 of Arisumi et al. (ICRA 2007): hand force on the box, region of (15)-(18) and the preliminary motion.
# canvas: 760x600
# Data: fig14_hand_force.csv from `dynlift figures`, columns series,t [s],f_hx,f_hz [N].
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
set key top left box opaque samplen 2
xy(s) = is(s) ? $3 : NaN
plot datafile using (xy("region")):4 with filledcurves closed fs solid 0.45 lc rgb "#e34a33" title "allowed by (15)–(18)", \
     ''       using (xy("curve")):4 with lines lw 2.5 lc rgb "#1f3b73" title "preliminary motion", \
     ''       using (xy("start")):4 with points pt 7 ps 1.6 lc rgb "#1f3b73" title "t = 0", \
     ''       using (xy("impact")):4 with points pt 5 ps 1.6 lc rgb "#1f3b73" title "impact (t = t_f/2)"
