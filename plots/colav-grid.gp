# colav grid: tracks of both ships for every encounter angle of one (rudder, speed ratio), north
# up, with the target's Safe-Guard Ring at CPA (cf. Yang 2006, Figs. 7-18).
# Usage: gnuplot -e "own='own.csv'; target='target.csv'; ring='ring.csv'; lab='lab.csv'; out='grid.png'" plots/colav-grid.gp
# own, target, ring: east,north [m] per point, one block (two blank lines) per angle; lab: east,north,angle [deg]
# (each target's start, labelled with its encounter angle). Optional: title='...'.
if (!exists("out")) out = 'grid.png'
if (!exists("title")) title = 'colav grid'
set terminal pngcairo size 1100,1000 noenhanced font ',10'
set output out
set datafile separator ','
set grid
set size ratio -1
set title title
set xlabel 'east [m]'
set ylabel 'north [m]'
set key outside right top
plot own using 1:2 with lines lw 2 lc rgb '#1f4fbf' title 'own ship', \
     target using 1:2 with lines lw 1 lc rgb '#bf1f1f' title 'target', \
     ring using 1:2 with lines lw 1 dt 2 lc rgb '#bf7f1f' title 'Safe-Guard Ring at CPA', \
     lab using 1:2:3 with labels offset 0,0.8 textcolor rgb '#bf1f1f' notitle
