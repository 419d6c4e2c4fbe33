# crossdyn report plot: zero_gravity_spin: joint separation
# Run from the report directory: gnuplot plots/zero_gravity_spin__joint_separation.gp
set terminal svg size 960,560 dynamic noenhanced font 'sans,12' background '#ffffff'
set encoding utf8
set output 'plots/zero_gravity_spin__joint_separation.svg'
set datafile separator ','
F = 1.0000000000000001e-17  # log-axis floor: smaller values (and zeros) are drawn here
fl(y) = (y != y) ? NaN : (y > F ? y : F)
set title 'zero_gravity_spin: joint separation'
set xlabel 'time t (s)'
set ylabel 'largest joint gap (m)'
set key outside below center horizontal Left reverse noenhanced maxcols 3 spacing 1.1
set grid xtics ytics lc rgb '#dddddd'
set logscale y
set format y '%.0e'
set mytics 1  # no minor ticks: a decade per major tick
plot \
  'data/zero_gravity_spin__ode_step.csv' skip 1 using 1:(fl(abs($5))) with lines lc rgb '#e69f00' dt 1 lw 3.4 title 'ode:step'
