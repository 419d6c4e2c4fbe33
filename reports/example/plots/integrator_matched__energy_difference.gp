# crossdyn report plot: integrator_matched: energy against the matched twin
# Run from the report directory: gnuplot plots/integrator_matched__energy_difference.gp
set terminal svg size 960,560 dynamic noenhanced font 'sans,12' background '#ffffff'
set encoding utf8
set output 'plots/integrator_matched__energy_difference.svg'
set datafile separator ','
F = 1.0000000000000001e-17  # log-axis floor: smaller values (and zeros) are drawn here
fl(y) = (y != y) ? NaN : (y > F ? y : F)
set title 'integrator_matched: energy against the matched twin'
set xlabel 'time t (s)'
set ylabel '|E(t) − E_twin(t)| / energy scale (1)'
set key outside below center horizontal Left reverse noenhanced maxcols 3 spacing 1.1
set grid xtics ytics lc rgb '#dddddd'
set logscale y
set format y '%.0e'
set mytics 1  # no minor ticks: a decade per major tick
plot \
  'data/integrator_matched__analytic_rk4.csv' skip 1 using 1:(fl(abs($3))) with lines lc rgb '#0072b2' dt 1 lw 3.4 title 'analytic:rk4', \
  'data/integrator_matched__mujoco_euler.csv' skip 1 using 1:(fl(abs($3))) with lines lc rgb '#d55e00' dt 1 lw 2.9 title 'mujoco:euler', \
  'data/integrator_matched__mujoco_rk4.csv' skip 1 using 1:(fl(abs($3))) with lines lc rgb '#009e73' dt 1 lw 2.4 title 'mujoco:rk4', \
  'data/integrator_matched__bullet_rk4.csv' skip 1 using 1:(fl(abs($3))) with lines lc rgb '#cc79a7' dt 1 lw 1.9 title 'bullet:rk4'
