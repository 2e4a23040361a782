# Fig. 16 of Arisumi et al. (ICRA 2007): stick-figure snapshots through the lift.
# canvas: 1400x420
# Data: fig16_snapshots.csv from `dynlift figures`, columns frame,t [s],phase,part,x1,z1,x2,z2 [m].
# Redraw by hand: gnuplot -e "set terminal pngcairo; set output 'a.png'" fig16_snapshots.gp
if (!exists("datafile")) datafile = "fig16_snapshots.csv"
set encoding utf8
set datafile separator ","
set datafile missing "nan"
set datafile columnheaders
# Rows of one series are picked by name; the others become NaN, which gnuplot skips.
is(s) = strcol(1) eq s

set title "Fig. 16 — snapshots through the lift (frames drawn 1.1 m apart)"
set xlabel "x [m] of the first frame  (each next frame shifted by 1.1 m)"
set ylabel "z [m]"
set size ratio -1
set key top left horizontal samplen 2
set yrange [-0.3:1.75]
set grid ytics lc rgb "#eeeeee"
dx = 1.1
pre(c) = strcol(3) eq "preliminary" && strcol(4) ne "box" ? c : NaN
post(c) = strcol(3) ne "preliminary" && strcol(4) ne "box" ? c : NaN
box(c) = strcol(4) eq "box" ? c : NaN
plot datafile using (box($5 + dx*$1)):6:($7-$5):($8-$6) with vectors nohead lw 1.5 lc rgb "#8c564b" title "box", \
     ''       using (pre($5 + dx*$1)):6:($7-$5):($8-$6) with vectors nohead lw 2.5 lc rgb "#1f77b4" title "preliminary motion", \
     ''       using (post($5 + dx*$1)):6:($7-$5):($8-$6) with vectors nohead lw 2.5 lc rgb "#2ca02c" title "after the impact", \
     ''       using (strcol(4) eq "head" ? dx*$1 : NaN):(-0.18):(strcol(3) eq "hold" ? sprintf("t ≥ %.2f s (held)", $2) : sprintf("t = %.2f s", $2)) with labels font ",10" notitle
