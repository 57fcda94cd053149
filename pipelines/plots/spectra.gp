# Fig. 14: power spectra of the light kernels along phi (log scale), with the 10% and 50% levels.
#   gnuplot -e "kernels='narrow wide'; dir='report/data'; out='x.png'" spectra.gp   (dir/spectrum-K.dat: v power)
set output out
set title "power spectra of the light kernels along phi"
set xlabel "frequency (cycles per 360°)"
set ylabel "power (1 = all the light)"
set logscale y
set yrange [1e-6:1.5]
set xrange [0:200]
set grid
set arrow from graph 0, first 0.1 to graph 1, first 0.1 nohead dt 2 lc rgb "gray30"
set arrow from graph 0, first 0.5 to graph 1, first 0.5 nohead dt 3 lc rgb "gray30"
set label "10%" at graph 0.94, first 0.13
set label "50%" at graph 0.94, first 0.65
plot for [k in kernels] sprintf("%s/spectrum-%s.dat", dir, k) using 1:($2 > 1e-12 ? $2 : 1e-12) with lines lw 2 title k
