# The feasibility map of the articulated model: object mass against object distance, exact design
# (`dynlift report`), each point a whole simulated lift.
# canvas: 900x720
# Data: feasibility_map_articulated.csv, columns x_c [m], m_obj [kg], class, half_dx [m], half_dm
# [kg] (half a grid cell); the last row, class "scenario", is the scenario's own box.
# Redraw by hand: gnuplot -e "set terminal pngcairo; set output 'a.png'" feasibility_map_articulated.gp
if (!exists("datafile")) datafile = "feasibility_map_articulated.csv"
set encoding utf8
set datafile separator ","
set datafile missing "nan"
set datafile columnheaders
is(s) = strcol(3) eq s

set title "Articulated model (simulate's): what the whole lift does, point by point"
set xlabel "object distance x_c  (grasp point ahead of B)  [m]"
set ylabel "object mass m_{obj}  [kg]"
set key outside bottom center horizontal maxrows 3 samplen 2 box
set autoscale fix
set yrange [0:*]  # the lightest row's cells reach below 0 kg
# One plot per class: the classes are discrete, each with its own key entry, and only the
# classes present get one (an empty title is no key entry).
cell(s) = is(s) ? $1 : NaN
stats datafile using (is("lifts") ? 1 : 0) nooutput
n_lifts = STATS_sum
stats datafile using (is("held_short") ? 1 : 0) nooutput
n_held = STATS_sum
stats datafile using (is("hops") ? 1 : 0) nooutput
n_hops = STATS_sum
stats datafile using (is("fails") ? 1 : 0) nooutput
n_fails = STATS_sum
stats datafile using (is("out_of_reach") ? 1 : 0) nooutput
n_reach = STATS_sum
stats datafile using (is("no_design") ? 1 : 0) nooutput
n_none = STATS_sum
key(n, text) = n > 0 ? text : ""
plot datafile using (cell("lifts")):2:($1-$4):($1+$4):($2-$5):($2+$5) with boxxy fs solid 1.0 noborder fc rgb "#31a354" title key(n_lifts, "lifts: reaches upright"), \
     ''       using (cell("held_short")):2:($1-$4):($1+$4):($2-$5):($2+$5) with boxxy fs solid 1.0 noborder fc rgb "#a1d99b" title key(n_held, "held short of upright"), \
     ''       using (cell("hops")):2:($1-$4):($1+$4):($2-$5):($2+$5) with boxxy fs solid 1.0 noborder fc rgb "#fdae6b" title key(n_hops, "hops: the impact pulls the foot down"), \
     ''       using (cell("fails")):2:($1-$4):($1+$4):($2-$5):($2+$5) with boxxy fs solid 1.0 noborder fc rgb "#d9d9d9" title key(n_fails, "fails: falls, ZMP or (15)–(20)"), \
     ''       using (cell("out_of_reach")):2:($1-$4):($1+$4):($2-$5):($2+$5) with boxxy fs pattern 4 noborder fc rgb "#7f7f7f" title key(n_reach, "out of the arm's reach"), \
     ''       using (cell("no_design")):2:($1-$4):($1+$4):($2-$5):($2+$5) with boxxy fs solid 1.0 noborder fc rgb "#756bb1" title key(n_none, "no design"), \
     ''       using (cell("scenario")):2 with points pt 3 ps 2.5 lw 2 lc rgb "#d62728" title "the scenario's box"
