# voyage analyse: the own ship's track with the targets it met and their closest approaches, in the
# local tangent plane (metres from the own ship's first fix, north up).
# Usage: gnuplot -e "own='own.csv'; targets='targets.csv'; cpa='cpa.csv'; out='track.png'; title='...'" plots/voyage-track.gp
if (!exists("out")) out = 'track.png'
if (!exists("title")) title = 'voyage'
set terminal pngcairo size 1100,1000 noenhanced font ',10'
set output out
set datafile separator ','
set key autotitle columnhead
set grid
set size ratio -1
set title title
set xlabel 'east [m]'
set ylabel 'north [m]'
plot targets using 4:3 with lines lw 1 lc rgb '#999999' title 'targets met', \
     own using 4:3 with lines lw 3 lc rgb '#1f77b4' title 'own ship', \
     cpa using 3:2 with points pt 7 ps 1.5 lc rgb '#d62728' title 'closest approaches', \
     cpa using 3:2:(sprintf('%d', $1)) with labels offset 1.2,0.8 notitle
