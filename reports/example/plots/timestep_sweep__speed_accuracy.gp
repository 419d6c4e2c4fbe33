# crossdyn report plot: timestep_sweep: speed against accuracy
# Run from the report directory: gnuplot plots/timestep_sweep__speed_accuracy.gp
set terminal svg size 960,560 dynamic noenhanced font 'sans,12' background '#ffffff'
set encoding utf8
set output 'plots/timestep_sweep__speed_accuracy.svg'
set datafile separator ','
F = 1.0000000000000001e-17  # log-axis floor: smaller values (and zeros) are drawn here
fl(y) = (y != y) ? NaN : (y > F ? y : F)
set title 'timestep_sweep: speed against accuracy'
set xlabel 'speed (steps per second of wall-clock time, 1/s)'
set ylabel 'max joint-angle error over the run (rad)'
set key outside below center horizontal Left reverse noenhanced maxcols 3 spacing 1.1
set grid xtics ytics lc rgb '#dddddd'
set logscale y
set format y '%.0e'
set mytics 1  # no minor ticks: a decade per major tick
set logscale x
set format x '%.0e'
set mxtics 1
plot \
  'data/timestep_sweep__analytic_rk4.csv' skip 1 using 3:(fl($2)) with linespoints pt 7 lc rgb '#0072b2' dt 1 lw 3.4 ps 1.5 title 'analytic:rk4', \
  'data/timestep_sweep__mujoco_euler.csv' skip 1 using 3:(fl($2)) with linespoints pt 7 lc rgb '#d55e00' dt 1 lw 2.9 ps 1.3 title 'mujoco:euler', \
  'data/timestep_sweep__mujoco_rk4.csv' skip 1 using 3:(fl($2)) with linespoints pt 7 lc rgb '#009e73' dt 1 lw 2.4 ps 1.1 title 'mujoco:rk4', \
  'data/timestep_sweep__bullet_rk4.csv' skip 1 using 3:(fl($2)) with linespoints pt 7 lc rgb '#cc79a7' dt 1 lw 1.9 ps 0.9 title 'bullet:rk4', \
  'data/timestep_sweep__ode_step.csv' skip 1 using 3:(fl($2)) with linespoints pt 7 lc rgb '#e69f00' dt 1 lw 1.4 ps 0.7 title 'ode:step'
