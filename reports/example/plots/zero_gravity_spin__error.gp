# crossdyn report plot: zero_gravity_spin: joint-angle error against the reference
# Run from the report directory: gnuplot plots/zero_gravity_spin__error.gp
set terminal svg size 960,560 dynamic noenhanced font 'sans,12' background '#ffffff'
set encoding utf8
set output 'plots/zero_gravity_spin__error.svg'
set datafile separator ','
F = 1.0000000000000001e-17  # log-axis floor: smaller values (and zeros) are drawn here
fl(y) = (y != y) ? NaN : (y > F ? y : F)
set title 'zero_gravity_spin: joint-angle error against the reference'
set xlabel 'time t (s)'
set ylabel 'max over joints |q_i − q_ref,i| (rad)'
set key outside below center horizontal Left reverse noenhanced maxcols 3 spacing 1.1
set grid xtics ytics lc rgb '#dddddd'
set logscale y
set format y '%.0e'
set mytics 1  # no minor ticks: a decade per major tick
plot \
  'data/zero_gravity_spin__analytic_rk4.csv' skip 1 using 1:(fl($2)) with lines lc rgb '#0072b2' dt 1 lw 3.4 title 'analytic:rk4', \
  'data/zero_gravity_spin__mujoco_euler.csv' skip 1 using 1:(fl($2)) with lines lc rgb '#d55e00' dt 1 lw 2.9 title 'mujoco:euler', \
  'data/zero_gravity_spin__mujoco_rk4.csv' skip 1 using 1:(fl($2)) with lines lc rgb '#009e73' dt 1 lw 2.4 title 'mujoco:rk4', \
  'data/zero_gravity_spin__bullet_rk4.csv' skip 1 using 1:(fl($2)) with lines lc rgb '#cc79a7' dt 1 lw 1.9 title 'bullet:rk4', \
  'data/zero_gravity_spin__ode_step.csv' skip 1 using 1:(fl($2)) with lines lc rgb '#e69f00' dt 1 lw 1.4 title 'ode:step', \
  fl(1.787459069646502e-14) with lines dt 2 lw 1.4 lc rgb '#444444' title 'reference''s own error (1.79e-14 rad)'
