# Convergence of a tune-los run: best J so far against simulations spent.
# Usage: gnuplot -e "csv='history.csv'; out='convergence.png'" plots/convergence.gp
if (!exists("csv")) csv = 'history.csv'
if (!exists("out")) out = 'convergence.png'
if (!exists("title")) title = 'tune-los convergence'
set terminal pngcairo size 900,600 noenhanced font ',10'
set output out
set datafile separator ','
set key autotitle columnhead
set grid
set title title
set xlabel 'simulations'
set ylabel 'J'
set logscale y
plot csv using 2:3 with steps lw 2 title 'best J so far', '' using 2:4 with points pt 7 ps 0.4 title 'current J (GA: population mean)'
