# Fig. 15: percentile plots of the angles between neighbouring directions (Delaunay edges), with the spacing each
# kernel needs if frequencies below 10% (dashed) or 50% (dotted) of the power may be ignored.
#   gnuplot -e "names='adaptive fixed'; wides='adaptive' (runs with a two-level field); ref='adaptive-ref'; kernels='narrow wide'; dir='report/data'; out='x.png';
#               d10_narrow=..; d50_narrow=..; ..." edges.gp      (dir/NAME-edges.dat: angle_deg percentile wide)
set output out
set title "angles between neighbouring sample directions"
set xlabel "edge angle (degrees)"
set ylabel "percentile"
set yrange [0:100]
set xrange [0:*]
set grid
set key bottom right
colours = "#1f77b4 #d62728 #7f7f7f #9467bd #8c564b"
i = 0
do for [k in kernels] {
  i = i + 1
  d10 = value("d10_" . k)
  d50 = value("d50_" . k)
  set arrow from d10, graph 0 to d10, graph 1 nohead dt 2 lw 1.5 lc rgb word(colours, i)
  set arrow from d50, graph 0 to d50, graph 1 nohead dt 3 lw 1.5 lc rgb word(colours, i)
  set label sprintf("%s d10%% %.2f°", k, d10) at d10, graph (0.62 - 0.05 * i) right offset -0.5, 0 font ",9"
  set label sprintf("%s d50%% %.2f°", k, d50) at d50, graph (0.40 - 0.05 * i) left offset 0.5, 0 font ",9"
}
# (a plot's iteration over no words still runs once, so the wide ends are drawn only when a run has them)
if (words(wides) == 0) {
  plot sprintf("%s/%s-edges.dat", dir, ref) using 1:2 with lines lw 2 lc rgb "#1f77b4" title "dense reference", \
       for [n in names] sprintf("%s/%s-edges.dat", dir, n) using 1:2 with lines lw 2 title n
} else {
  plot sprintf("%s/%s-edges.dat", dir, ref) using 1:2 with lines lw 2 lc rgb "#1f77b4" title "dense reference", \
       for [n in names] sprintf("%s/%s-edges.dat", dir, n) using 1:2 with lines lw 2 title n, \
       for [n in wides] sprintf("%s/%s-edges.dat", dir, n) using ($3 > 0 ? $1 : 1/0):2 with points pt 6 ps 0.5 \
         lc rgb "black" title sprintf("%s: an end re-recorded wide", n)
}
