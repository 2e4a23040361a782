# Fig. 10 of Arisumi et al. (ICRA 2007): lifting height, the hand's circle about B from C_e to C_s.
# canvas: 760x600
# Data: fig10_lifting_height.csv from `dynlift figures`, columns series,label,x,z [m].
# Redraw by hand: gnuplot -e "set terminal pngcairo; set output 'a.png'" fig10_lifting_height.gp
if (!exists("datafile")) datafile = "fig10_lifting_height.csv"
set encoding utf8
set datafile separator ","
set datafile missing "nan"
set datafile columnheaders
# Rows of one series are picked by name; the others become NaN, which gnuplot skips.
is(s) = strcol(1) eq s

set title "Fig. 10 — lifting height"
set xlabel "x [m]  (forward, B = foot centre)"
set ylabel "z [m]  (up)"
set size ratio -1
set grid lc rgb "#eeeeee"
set key outside bottom center horizontal maxrows 2 samplen 2
set xrange [-0.25:*]
set yrange [0:*]
xy(s) = is(s) ? $3 : NaN
plot datafile using (xy("circle")):4 with lines lw 1 dt 2 lc rgb "#888888" title "circle about B through C_e", \
     ''       using (xy("radius_e")):4 with lines lw 1 lc rgb "#888888" notitle, \
     ''       using (xy("radius_s")):4 with lines lw 1 lc rgb "#888888" notitle, \
     ''       using (xy("z_lift")):4 with lines lw 1.5 dt 3 lc rgb "#d62728" title "z = z_{lift}", \
     ''       using (xy("arc")):4 with lines lw 3 lc rgb "#1f77b4" title "hand, C_e → C_s", \
     ''       using (xy("A_arc")):4 with lines lw 2 lc rgb "#2ca02c" title "whole CoM A → upright", \
     ''       using (xy("point")):4 with points pt 7 ps 1.2 lc rgb "black" notitle, \
     ''       using (is("point") && strcol(2) ne "A (upright)" ? $3 : NaN):4:(strcol(2)) with labels offset char 1.2,0.7 left notitle, \
     ''       using (is("point") && strcol(2) eq "A (upright)" ? $3 : NaN):4:(strcol(2)) with labels offset char -1,0.9 right notitle
