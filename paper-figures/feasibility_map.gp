# The feasibility map of the reduced model: object mass against object distance, exact design
# (`dynlift report`).
# canvas: 900x720
# Data: feasibility_map.csv, columns x_c [m], m_obj [kg], class, static_any_posture (1: some
# posture holds the box statically), in three blocks two blank lines apart: the grid (class per
# point), the largest mass the dynamic lift handles at each distance, the paper's own box.
if (!exists("datafile")) datafile = "feasibility_map.csv"
set encoding utf8
set datafile separator ","
set datafile missing "nan"
cls(s) = (s eq "dynamic_lift") ? 2 : ((s eq "static_lift") ? 1 : ((s eq "infeasible") ? 0 : NaN))
set palette defined (0 "#d9d9d9", 1 "#6baed6", 2 "#31a354")
set cbrange [0:2]  # each class exactly on its colour
unset colorbox
set title "Reduced model (verify's): where the dynamic lift succeeds and a static lift is impossible"
set xlabel "object distance x_c  (grasp point ahead of B)  [m]"
set ylabel "object mass m_{obj}  [kg]"
set key outside bottom center horizontal maxrows 3 samplen 2 box
set autoscale fix
# The classes are discrete: a key entry each, not a colour bar.
plot datafile index 0 using 1:2:(cls(strcol(3))) with image pixels notitle, \
     keyentry with boxes fs solid 1.0 fc rgb "#31a354" title "dynamic lift succeeds, static impossible (the paper's claim)", \
     keyentry with boxes fs solid 1.0 fc rgb "#6baed6" title "static lift possible from the starting posture", \
     keyentry with boxes fs solid 1.0 fc rgb "#d9d9d9" title "neither: the dynamic lift fails", \
     '' index 0 using 1:($4 == 1 ? $2 : NaN) with points pt 1 ps 0.5 lc rgb "#555555" title "some other posture could hold it statically", \
     '' index 1 using 1:2 with linespoints lw 2 pt 7 ps 0.6 lc rgb "#000000" title "largest liftable mass (dynamic)", \
     '' index 2 using 1:2 with points pt 3 ps 2.5 lw 2 lc rgb "#d62728" title "the scenario's box"
