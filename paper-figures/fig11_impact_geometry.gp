# Fig. 11 of Arisumi et al. (ICRA 2007): impact geometry, points A-G and lines l1-l3 to scale.
# canvas: 760x820
# Data: fig11_impact_geometry.csv from `dynlift figures`, columns series,label,x,z [m].
# Redraw by hand: gnuplot -e "set terminal pngcairo; set output 'a.png'" fig11_impact_geometry.gp
if (!exists("datafile")) datafile = "fig11_impact_geometry.csv"
set encoding utf8
set datafile separator ","
set datafile missing "nan"
set datafile columnheaders
# Rows of one series are picked by name; the others become NaN, which gnuplot skips.
is(s) = strcol(1) eq s

set title "Fig. 11 — impact geometry (to scale)"
set xlabel "x [m]  (forward, B = foot centre)"
set ylabel "z [m]  (up)"
set size ratio -1
set grid lc rgb "#eeeeee"
set key outside bottom center horizontal maxrows 4 samplen 2
xy(s) = is(s) ? $3 : NaN
# Labels that would sit on their neighbour (G next to F, l_3 next to l_2) go to the other side.
left(l) = l eq "G" || l eq "l_3"
plot datafile using (xy("floor")):4 with lines lw 2 lc rgb "#aaaaaa" notitle, \
     ''       using (xy("l1")):4 with lines lw 2 lc rgb "#1f77b4" title "l_1 (lifting direction, through C)", \
     ''       using (xy("l2")):4 with lines lw 2 dt 2 lc rgb "#2ca02c" title "l_2 (through A)", \
     ''       using (xy("l3")):4 with lines lw 2 dt 4 lc rgb "#9467bd" title "l_3 (through D)", \
     ''       using (xy("BE")):4 with lines lw 1.5 lc rgb "black" title "BE ⟂ l_1", \
     ''       using (xy("axis_x")):4 with lines lw 2 lc rgb "#d62728" notitle, \
     ''       using (xy("axis_z")):4 with lines lw 2 lc rgb "#d62728" notitle, \
     ''       using (xy("v_D")):4 with lines lw 2.5 lc rgb "#ff7f0e" title "pre-impact v_D", \
     ''       using (xy("point")):4 with points pt 7 ps 1.1 lc rgb "black" notitle, \
     ''       using (xy("F_printed")):4 with points pt 4 ps 1.6 lw 2 lc rgb "#d62728" title "F from eq. (6) as printed", \
     ''       using (strlen(strcol(2)) > 0 && !left(strcol(2)) ? $3 : NaN):4:(strcol(2)) with labels offset char 0.9,0.7 left notitle, \
     ''       using (left(strcol(2)) ? $3 : NaN):4:(strcol(2)) with labels offset char -0.9,-0.7 right notitle
