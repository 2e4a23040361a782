# Robustness study: every sample at the true values of the two most influential keys, coloured by outcome.
# canvas: 800x600
# Data: robustness_scatter.csv: x, y, success (1/0), outcomes, x_key, y_key.
if (!exists("datafile")) datafile = "robustness_scatter.csv"
set encoding utf8
set datafile separator ","
xkey = system("sed -n 2p '" . datafile . "' | cut -d, -f5")
ykey = system("sed -n 2p '" . datafile . "' | cut -d, -f6")
set title "Robustness: the two most influential keys, coloured by outcome" noenhanced
set xlabel xkey noenhanced
set ylabel ykey noenhanced
set grid
set key outside right top box
plot datafile skip 1 using 1:($3 == 1 ? $2 : NaN) with points pt 7 ps 0.7 lc rgb "#31a354" title "succeeded", \
     '' skip 1 using 1:($3 == 0 ? $2 : NaN) with points pt 7 ps 0.7 lc rgb "#de2d26" title "failed"
