# voyage analyse: the ship domain from the data (smallest NDCPA at the avoidance start per Tam &
# Bucknall sector, in own-ship lengths) beside Fujii & Tanaka's ellipse and Goodwin's sectors, as a
# polar plot with the bow up and bearings clockwise.
# Usage: gnuplot -e "csv='domain.csv'; out='domain.png'; title='...'" plots/voyage-domain.gp
if (!exists("out")) out = 'domain.png'
if (!exists("title")) title = 'ship domain'
set terminal pngcairo size 900,900 noenhanced font ',10'
set output out
set datafile separator ','
set key autotitle columnhead
set polar
set angles degrees
set theta top clockwise
set grid polar 45
unset xtics
unset ytics
unset border
set size square
set title title
set rtics
plot csv index 1 using 1:2 with lines lw 2 lc rgb '#1f77b4' title 'Fujii & Tanaka [L]', \
     csv index 1 using 1:3 with lines lw 2 dt 2 lc rgb '#ff7f0e' title 'Goodwin [L]', \
     csv index 0 using 1:2 with linespoints lw 3 pt 7 lc rgb '#d62728' title 'data: min NDCPA at the start [L]'
