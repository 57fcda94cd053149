# Fig. 7: total squared error against the dense reference, against the number of images: one curve per run (an
# adaptive run: one point per iteration; a fixed run and a two-level field: one point each, a two-level field at
# the images it took: n + the p re-recorded wide).
#   gnuplot -e "names='adaptive fixed'; dir='report/data'; out='x.png'" curve.gp   (dir/NAME-curve.dat: images sse rel)
set output out
set title "total squared error against the dense reference"
set xlabel "images"
set ylabel "total SSE"
set logscale y
set grid
set key top right
plot for [n in names] sprintf("%s/%s-curve.dat", dir, n) using 1:2 with linespoints pt 7 lw 2 title n
