# voyage analyse: one encounter's range, DCPA and TCPA against time, with the avoidance start and
# end marked (start_s, end_s; NaN when the own ship did not avoid).
# Usage: gnuplot -e "csv='enc.csv'; out='encounter-1.png'; title='...'; start_s=NaN; end_s=NaN" plots/voyage-encounter.gp
if (!exists("out")) out = 'encounter.png'
if (!exists("title")) title = 'encounter'
if (!exists("start_s")) start_s = NaN
if (!exists("end_s")) end_s = NaN
set terminal pngcairo size 1100,800 noenhanced font ',10'
set output out
set datafile separator ','
set key autotitle columnhead
set grid
set multiplot layout 2,1 title title
if (start_s == start_s) { set arrow 1 from start_s, graph 0 to start_s, graph 1 nohead dt 2 lc rgb '#2ca02c' lw 2 }
if (end_s == end_s) { set arrow 2 from end_s, graph 0 to end_s, graph 1 nohead dt 2 lc rgb '#9467bd' lw 2 }
set ylabel 'distance [m]'
plot csv using 1:2 with lines lw 2 title 'range', csv using 1:3 with lines lw 2 title 'DCPA', \
     NaN with lines dt 2 lc rgb '#2ca02c' lw 2 title 'avoidance start', NaN with lines dt 2 lc rgb '#9467bd' lw 2 title 'avoidance end'
set xlabel 't from the first tick in range [s]'
set ylabel 'TCPA [s]'
plot csv using 1:4 with lines lw 2 lc rgb '#ff7f0e' title 'TCPA', 0 with lines lc rgb 'black' notitle
unset multiplot
