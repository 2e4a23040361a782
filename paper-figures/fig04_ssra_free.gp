# Fig. 4 of Arisumi et al. (ICRA 2007): static stable reachable area (SsRA) of the hand, no load.
# canvas: 760x780
# Data: fig04_ssra_free.csv from `dynlift figures`, columns series,x1,z1,x2,z2 [m].
# Redraw by hand: gnuplot -e "set terminal pngcairo; set output 'a.png'" fig04_ssra_free.gp
if (!exists("datafile")) datafile = "fig04_ssra_free.csv"
set encoding utf8
set datafile separator ","
set datafile missing "nan"
set datafile columnheaders
# Rows of one series are picked by name; the others become NaN, which gnuplot skips.
is(s) = strcol(1) eq s

set title "Fig. 4 — static stable reachable area of the hand, no load"
set xlabel "x [m]  (forward, B = foot centre)"
set ylabel "z [m]  (up)"
set size ratio -1
set xrange [-0.85:1.25]
set yrange [-0.05:1.8]
set grid lc rgb "#eeeeee"
set key outside bottom center horizontal maxrows 2 samplen 2
rect(s) = is(s) ? ($2 + $4) / 2 : NaN
plot datafile using (rect("reachable")):(($3+$5)/2):2:4:($3-0.001):($5+0.001) with boxxy fs solid 1.0 noborder fc rgb "#fde9c4" title "reachable, robot tips", \
     ''       using (rect("ssra")):(($3+$5)/2):2:4:($3-0.001):($5+0.001) with boxxy fs solid 1.0 noborder fc rgb "#a6a6a6" title "SsRA (grey, as the paper)", \
     ''       using (is("robot") ? $2 : NaN):3:($4-$2):($5-$3) with vectors nohead lw 3 lc rgb "#1f77b4" title "initial posture (scale)", \
     ''       using (is("foot") ? $2 : NaN):3:($4-$2):($5-$3) with vectors nohead lw 6 lc rgb "#d62728" title "foot [S_h, S_t]"
