# Fig. 7: total squared error against the dense reference, against the number of images: one curve per run (an
# adaptive run: one point per iteration; a fixed run and a two-level field: one point each, a two-level field at
# the images it took: n + the p re-recorded wide). Dashed, for an adaptive run: the total SSE its own images estimate
# at each iteration (refine-next's estimated_relative_error on the same scale), no reference needed.
#   gnuplot -e "names='adaptive fixed'; dir='report/data'; out='x.png'" curve.gp   (dir/NAME-curve.dat: images sse rel est)
set output out
set title "total squared error against the dense reference"
set xlabel "images"
set ylabel "total SSE"
curve(i) = sprintf("%s/%s-curve.dat", dir, word(names, i))
# a log scale needs an error above 0 somewhere: a scene that is black everywhere (the virtual rig's empty scene) has none
files = ""
do for [i = 1:words(names)] { files = files . " " . curve(i) }
if (system("awk '$2 > 0 { n++ } END { print n + 0 }'" . files) + 0 > 0) { set logscale y } else { set yrange [0:1] }
set grid
set key top right
set datafile missing "?"
# the runs with an estimate (a fixed run has "?", a two-level field no fourth column), by their place in names
estimated = ""
do for [i = 1:words(names)] {
  if (system(sprintf("awk 'NF >= 4 && $4 != \"?\" { n++ } END { print n + 0 }' %s", curve(i))) + 0 > 0) { estimated = estimated . " " . i }
}
runs = "for [i = 1:words(names)] curve(i) using 1:2 with linespoints pt 7 lw 2 lc i title word(names, i)"
estimates = "for [k in estimated] curve(k + 0) using 1:4 with lines dt 2 lw 1 lc (k + 0) " . \
            "title sprintf('%s, estimated from its own images', word(names, k + 0))"
eval "plot " . runs . (strlen(estimated) > 0 ? ", " . estimates : "")
