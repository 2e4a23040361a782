# Robustness study: the probability of success and of each outcome class, with Wilson 95 % intervals.
# canvas: 800x520
# Data: robustness_success.csv: class, probability, ci_low, ci_high, count (first row: success).
if (!exists("datafile")) datafile = "robustness_success.csv"
set encoding utf8
set datafile separator ","
set title "Robustness: probability of success and of each outcome class (Wilson 95 % intervals)"
set ylabel "probability"
set yrange [0:1.05]
set style fill solid 0.6 border -1
set boxwidth 0.6
set xtics rotate by -30 noenhanced
set grid ytics
set key off
plot datafile skip 1 using 0:2:xtic(1) with boxes lc rgb "#3182bd", \
     '' skip 1 using 0:2:3:4 with yerrorbars lc rgb "black" pt 0 lw 1.5
