# Fig. 5: the sample directions on the hemisphere (polar: radius = theta, angle = phi), coloured by the iteration
# that inserted them; a two-level field's wide directions drawn as open circles.
#   gnuplot -e "in='x.dat'; out='x.png'; name='adaptive'" directions.gp     (x.dat: theta_deg phi_deg iteration kernel)
stats in using 3 nooutput  # (before polar mode, where stats is not available)
set output out
set title sprintf("%s: light directions by iteration of insertion", name)
set polar
set angles degrees
set size square
set grid polar 30
unset border
unset xtics
unset ytics
set rrange [0:90]
set rtics 30 format "%g°"
set ttics 0,45 format "%g°"
set palette defined (0 "black", 1 "#1f3a93", 2 "#2ca02c", 3 "#ff7f0e", 4 "#d62728")
set cblabel "iteration"
set cbrange [0:(STATS_max > 0 ? STATS_max : 1)]
plot in using 2:1:3 with points pt 7 ps 0.7 lc palette title "direction (colour: iteration)", \
     in using 2:(stringcolumn(4) eq "narrow" ? 1/0 : $1) with points pt 6 ps 1.6 lc rgb "#2ca02c" title "re-recorded wide (two-level)"
