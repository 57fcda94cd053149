# Fig. 6: each reference direction's squared error (sum over pixels and channels), on the hemisphere.
#   gnuplot -e "in='x.dat'; out='x.png'; name='adaptive'" errors.gp      (x.dat: theta_deg phi_deg sse)
set output out
set title sprintf("%s: squared error of each reference direction", name)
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
set logscale cb
set format cb "%.0e"
set cblabel "SSE"
set palette rgb 33,13,10
plot in using 2:1:($3 > 0 ? $3 : 1e-12) with points pt 7 ps 0.8 lc palette notitle
