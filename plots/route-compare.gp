# Three runs on a route (route_report.py's decimated series): track, cross-track error, speed through
# the water, look-ahead distance. Usage:
#   gnuplot -e "f1='a.dat'; l1='paper'; f2='b.dat'; l2='distance'; f3='c.dat'; l3='tuned'; wp='wp.dat'; out='x.png'; title='t'" plots/route-compare.gp
if (!exists("out")) out = 'route.png'
if (!exists("title")) title = 'route'
set terminal pngcairo size 1500,1000 noenhanced font ',10'
set output out
set datafile separator ','
set key autotitle columnhead
set grid
set multiplot layout 2,2 title title
set title 'track (north up); way-points as circles'
set xlabel 'east y [m]'
set ylabel 'north x [m]'
set size ratio -1
plot wp using 2:1 with linespoints pt 6 ps 2 lc rgb 'gray' dt 2 title 'route', \
     f1 using 3:2 with lines lt 1 lw 2 title l1, f2 using 3:2 with lines lt 2 lw 2 title l2, f3 using 3:2 with lines lt 3 lw 2 title l3
set size noratio
set title 'distance to the route, signed (positive = starboard)'
set xlabel 't [s]'
set ylabel 'Pe [m]'
plot f1 using 1:4 with lines lw 2 title l1, f2 using 1:4 with lines lw 2 title l2, f3 using 1:4 with lines lw 2 title l3
set title 'speed through the water'
set ylabel 'U [m/s]'
plot f1 using 1:5 with lines lw 2 title l1, f2 using 1:5 with lines lw 2 title l2, f3 using 1:5 with lines lw 2 title l3
set title 'look-ahead distance Delta the law uses'
set ylabel 'Delta [m]'
plot f1 using 1:6 with lines lw 2 title l1, f2 using 1:6 with lines lw 2 title l2, f3 using 1:6 with lines lw 2 title l3
unset multiplot
