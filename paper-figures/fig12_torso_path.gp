# Fig. 12 of Arisumi et al. (ICRA 2007): torso path D0 -> D and the initial and impact postures.
# canvas: 760x680
# Data: fig12_torso_path.csv from `dynlift figures`, columns series,label,x1,z1,x2,z2 [m].
# Redraw by hand: gnuplot -e "set terminal pngcairo; set output 'a.png'" fig12_torso_path.gp
if (!exists("datafile")) datafile = "fig12_torso_path.csv"
set encoding utf8
set datafile separator ","
set datafile missing "nan"
set datafile columnheaders
# Rows of one series are picked by name; the others become NaN, which gnuplot skips.
is(s) = strcol(1) eq s

set title "Fig. 12 — torso path and the initial and impact postures"
set xlabel "x [m]  (forward, B = foot centre)"
set ylabel "z [m]  (up)"
set size ratio -1
set grid lc rgb "#eeeeee"
set key top right box opaque samplen 2
set yrange [-0.05:*]
seg(s) = is(s) ? $3 : NaN
plot datafile using (seg("box")):4:($5-$3):($6-$4) with vectors nohead lw 1.5 lc rgb "#8c564b" title "box", \
     ''       using (seg("initial")):4:($5-$3):($6-$4) with vectors nohead lw 3 lc rgb "#9ecae1" title "initial posture (t = 0)", \
     ''       using (seg("impact")):4:($5-$3):($6-$4) with vectors nohead lw 3 lc rgb "#08519c" title "impact posture (t = t_f/2)", \
     ''       using (seg("path")):4:($5-$3):($6-$4) with vectors nohead lw 3 lc rgb "#d62728" title "torso CoM path D_0 → D", \
     ''       using (seg("point")):4 with points pt 7 ps 1.2 lc rgb "black" notitle, \
     ''       using (seg("point")):4:(strcol(2)) with labels offset char 1,0.8 left notitle
