# crossdyn report plot: inverse_dynamics: dynamics terms against the analytic model
# Run from the report directory: gnuplot plots/inverse_dynamics__torque_terms.gp
set terminal svg size 960,560 dynamic noenhanced font 'sans,12' background '#ffffff'
set encoding utf8
set output 'plots/inverse_dynamics__torque_terms.svg'
set datafile separator ','
F = 1.0000000000000001e-17  # log-axis floor: smaller values (and zeros) are drawn here
fl(y) = (y != y) ? NaN : (y > F ? y : F)
set title 'inverse_dynamics: dynamics terms against the analytic model'
set xlabel 'term of tau = M(q) qdd + C(q,qd) qd + G(q)'
set ylabel 'max abs error over the states (N·m; M in kg·m²)'
set key outside below center horizontal Left reverse noenhanced maxcols 3 spacing 1.1
set grid xtics ytics lc rgb '#dddddd'
set logscale y
set format y '%.0e'
set mytics 1  # no minor ticks: a decade per major tick
set style data histograms
set style histogram clustered gap 1
set style fill solid 0.85 border -1
set boxwidth 0.9 relative
set xtics noenhanced
set yrange [F:*]  # bars rise from the floor
plot \
  'data/inverse_dynamics__terms.csv' skip 1 using (fl($2)):xtic(1) lc rgb '#0072b2' title 'analytic:rk4', \
  '' skip 1 using (fl($3)) lc rgb '#d55e00' title 'mujoco:euler', \
  '' skip 1 using (fl($4)) lc rgb '#009e73' title 'mujoco:rk4', \
  '' skip 1 using (fl($5)) lc rgb '#cc79a7' title 'bullet:rk4'
