# The feasibility map: object mass against object distance, exact design (`dynlift report`).
# canvas: 820x600
# Data: feasibility_map.csv, columns x_c [m], m_obj [kg], class, in three blocks two blank
# lines apart: the grid (class per point), the largest mass the dynamic lift handles at each
# distance, the paper's own box.
if (!exists("datafile")) datafile = "feasibility_map.csv"
set encoding utf8
set datafile separator ","
set datafile missing "nan"
cls(s) = (s eq "dynamic_lift") ? 2 : ((s eq "static_lift") ? 1 : ((s eq "infeasible") ? 0 : NaN))
set palette defined (0 "#d9d9d9", 1 "#6baed6", 2 "#31a354")
set cbrange [-0.5:2.5]
set cbtics ("neither" 0, "static" 1, "dynamic\nonly" 2)
set title "Feasibility: a static lift is impossible but the dynamic lift succeeds (green)"
set xlabel "object distance x_c  (grasp point ahead of B)  [m]"
set ylabel "object mass m_{obj}  [kg]"
set key top right box opaque
set autoscale fix
plot datafile index 0 using 1:2:(cls(strcol(3))) with image pixels notitle, \
     '' index 1 using 1:2 with linespoints lw 2 pt 7 ps 0.6 lc rgb "#000000" title "largest liftable mass (dynamic)", \
     '' index 2 using 1:2 with points pt 3 ps 2.5 lw 2 lc rgb "#d62728" title "the paper's box (4.5 kg at 0.54 m)"
