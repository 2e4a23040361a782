# Robustness study: the logistic-regression effect of each uncertain key, most influential first.
# canvas: 800x520
# Data: robustness_sensitivity.csv: rank, key, effect, ci_low, ci_high.
if (!exists("datafile")) datafile = "robustness_sensitivity.csv"
set encoding utf8
set datafile separator ","
set title "Robustness: effect on the log-odds of success per standard deviation of each key (95 % intervals)"
set ylabel "effect on log-odds of success"
set style fill solid 0.6 border -1
set boxwidth 0.6
set xtics rotate by -30 noenhanced
set grid ytics
set xzeroaxis lt -1
set key off
plot datafile skip 1 using 0:3:xtic(2) with boxes lc rgb "#e6550d", \
     '' skip 1 using 0:3:4:5 with yerrorbars lc rgb "black" pt 0 lw 1.5
