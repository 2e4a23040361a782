# Fig. 5 of Arisumi et al. (ICRA 2007): SsRA with the box, and the hand's path P_s -> P_e.
# canvas: 760x800
# Data: fig05_ssra_loaded.csv from `dynlift figures`, columns series,x1,z1,x2,z2 [m].
# Redraw by hand: gnuplot -e "set terminal pngcairo; set output 'a.png'" fig05_ssra_loaded.gp
if (!exists("datafile")) datafile = "fig05_ssra_loaded.csv"
set encoding utf8
set datafile separator ","
set datafile missing "nan"
set datafile columnheaders
# Rows of one series are picked by name; the others become NaN, which gnuplot skips.
is(s) = strcol(1) eq s

set title "Fig. 5 — SsRA with the box, and the hand's path"
set xlabel "x [m]  (forward, B = foot centre)"
set ylabel "z [m]  (up)"
set size ratio -1
set xrange [-0.85:1.25]
set yrange [-0.05:1.8]
set grid lc rgb "#eeeeee"
set key outside bottom center horizontal maxrows 3 samplen 2
rect(s) = is(s) ? ($2 + $4) / 2 : NaN
seg(s) = is(s) ? $2 : NaN
plot datafile using (rect("ssra_lifted")):(($3+$5)/2):2:4:($3-0.001):($5+0.001) with boxxy fs pattern 4 noborder lc rgb "#7f7f7f" title "SsRA, box lifted (hatched, as the paper)", \
     ''       using (seg("floor_line")):3:($4-$2):($5-$3) with vectors nohead lw 6 lc rgb "#ff7f0e" title "SsRA, box on the floor (CoM within [S_h, S_b])", \
     ''       using (seg("box")):3:($4-$2):($5-$3) with vectors nohead lw 1.5 lc rgb "#8c564b" title "box", \
     ''       using (seg("robot")):3:($4-$2):($5-$3) with vectors nohead lw 3 lc rgb "#1f77b4" title "initial posture", \
     ''       using (seg("hand_path")):3:($4-$2):($5-$3) with vectors nohead lw 2 dt 2 lc rgb "#2ca02c" title "hand path about B", \
     ''       using (seg("foot")):3:($4-$2):($5-$3) with vectors nohead lw 6 lc rgb "#d62728" notitle, \
     ''       using (seg("P_s")):3 with points pt 7 ps 1.6 lc rgb "black" notitle, \
     ''       using (seg("P_s")):3:("P_s = C") with labels offset char 1.5,-0.8 left notitle, \
     ''       using (seg("P_e")):3 with points pt 5 ps 1.4 lc rgb "black" notitle, \
     ''       using (seg("P_e")):3:("P_e = C_s") with labels offset char 1.5,0.8 left notitle
