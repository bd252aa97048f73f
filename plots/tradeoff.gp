# Energy against position error over a sweep of the look-ahead Delta, for
# proportional LOS and ILOS. Usage: gnuplot -e "csv='tradeoff.csv'; out='tradeoff.png'; corridor=10" plots/tradeoff.gp
# CSV columns: law,lookahead_m,J,J_koyama,max_abs_cross_track_after_settling_m,rudder_rms_deg
if (!exists("out")) out = 'tradeoff.png'
if (!exists("corridor")) corridor = 10
set terminal pngcairo size 1400,600 noenhanced font ',10'
set output out
set datafile separator ','
set grid
set multiplot layout 1,2 title 'proportional LOS vs ILOS: energy against position error (sweep of Delta)'
set title 'Koyama energy vs max |Pe| after settling'
set xlabel 'max |Pe| after settling [m]'
set ylabel 'J_koyama [rad^2]'
set logscale xy
set arrow from corridor, graph 0 to corridor, graph 1 nohead dt 2 lc rgb 'red'
plot csv using ($1==0 ? $5 : 1/0):4 with linespoints pt 7 ps 0.6 title 'proportional LOS (paper law)', \
     csv using ($1==1 ? $5 : 1/0):4 with linespoints pt 5 ps 0.6 title 'ILOS (tuned kappa)'
unset arrow
set title 'J (Koyama + corridor penalty) vs Delta'
set xlabel 'Delta [m]'
set ylabel 'J'
plot csv using ($1==0 ? $2 : 1/0):3 with linespoints pt 7 ps 0.6 title 'proportional LOS', \
     csv using ($1==1 ? $2 : 1/0):3 with linespoints pt 5 ps 0.6 title 'ILOS'
unset multiplot
