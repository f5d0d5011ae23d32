# The chart of `shutter bench --against-cycles` (scripts/bench.sh --against-cycles calls this):
# for each scene, RMSE against the exact reference against seconds, log-log, one line per
# renderer and method, render time (left) and the whole process (right). Variables: csv
# (input), out (output prefix), term ("png" or "svg").
set datafile separator ","
set logscale xy
set grid
set key top right noenhanced font ",9"
if (term eq "svg") { set terminal svg size 1400,1000 dynamic font "DejaVu Sans,11"; ext = ".svg" } \
else { set terminal pngcairo size 1400,1000 font "DejaVu Sans,11"; ext = ".png" }
set termoption noenhanced
set output out.ext
scenes = "benchmark_wheel picket_fence"
# Cycles' four settings in blues and greens, shutter's methods in reds, purples and black.
lines = "cycles/sobol cycles/sobol-adaptive cycles/pmj cycles/pmj-adaptive " . \
  "shutter/default shutter/jittered shutter/adaptive-progressive-sobol " . \
  "shutter/adaptive-corners-level-0 shutter/adaptive-corners-level-1 " . \
  "shutter/adaptive-corners-level-2"
colours = "#1f77b4 #aec7e8 #2ca02c #98df8a #d62728 #ff7f0e #000000 #9467bd #c5b0d5 #8c564b"
line(r, m) = r."/".m
# Columns: scene, renderer, method, setting, rmse, flicker, render_seconds, whole_seconds.
set multiplot layout 2,2 title "Cycles and shutter in one run: error against time (frames 0-2, 360-degree shutter)" font ",14"
do for [s in scenes] {
  do for [c = 7:8] {
    set title s.(c == 7 ? ": render (Cycles' render calls; shutter's build + render + write)" : ": the whole process")
    set xlabel "seconds, 3 frames"
    set ylabel "RMSE against exact"
    plot for [i = 1:words(lines)] csv \
      using (strcol(1) eq s && line(strcol(2), strcol(3)) eq word(lines, i) ? column(c) : NaN):(column(5)) \
      with linespoints lw 2 pt 7 ps 0.6 lc rgb word(colours, i) title word(lines, i)
  }
}
unset multiplot
