# Fig. 13 of Arisumi et al. (ICRA 2007): the modified constant velocity (MCV50) cam curve.
# canvas: 800x520
# Data: fig13_cam_curve.csv from `dynlift figures`, columns T,S_c,V_c,A_c (dimensionless).
# Redraw by hand: gnuplot -e "set terminal pngcairo; set output 'a.png'" fig13_cam_curve.gp
if (!exists("datafile")) datafile = "fig13_cam_curve.csv"
set encoding utf8
set datafile separator ","
set datafile missing "nan"
set datafile columnheaders

set title "Fig. 13 — cam curve (modified constant velocity)"
set xlabel "dimensionless time T = t / t_f"
set ylabel "S_c, V_c  (dimensionless)"
set y2label "A_c  (dimensionless)"
set xrange [0:1]
set yrange [-1.5:1.5]
set y2range [-9.5:9.5]
set ytics nomirror
set y2tics
set grid xtics ytics lc rgb "#e0e0e0"
set xzeroaxis lc rgb "#888888"
set key at graph 0.02, graph 0.28 left Left reverse box opaque samplen 2
set arrow 1 from 0.5, graph 0 to 0.5, graph 1 nohead dt 2 lw 1.5 lc rgb "#444444"
set label 1 "impact at T = 1/2:\nS_c = 1/2, V_c = V_m" at 0.51, graph 0.90 left font ",10"

plot datafile using 1:2 with lines lw 2.5 lc rgb "#1f77b4" title "S_c  displacement", \
     ''       using 1:3 with lines lw 2.5 lc rgb "#2ca02c" title "V_c  velocity", \
     ''       using 1:4 axes x1y2 with lines lw 2 dt 4 lc rgb "#d62728" title "A_c  acceleration (right axis)"
