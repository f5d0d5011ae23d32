# Charts of `shutter bench` (scripts/bench.sh calls this): for each scene, error against time,
# error against samples with each method's fitted slope in its legend, and flicker against
# time, log-log, one line per method, at the 360-degree shutter. Variables: csv (input),
# out (output prefix), term ("png" or "svg").
set datafile separator ","
set logscale xy
set grid
set key outside right top noenhanced
set termoption noenhanced
# One colour per method, the same in every chart: a pattern's space-time cube and padded
# variants share its colour, with open markers and dashed and dotted lines; the adaptive
# refiners have colours no pattern has, and dashes.
names = "regular random jittered semi-jittered n-rooks multi-jittered poisson-disk " . \
  "best-candidate hammersley halton larcher-pillichshammer sobol adaptive-corners " . \
  "adaptive-progressive-sobol adaptive-progressive-sobol-from-1 adaptive-progressive-sobol-from-2"
colours = "#7f7f7f #bcbd22 #1f77b4 #aec7e8 #8c564b #e377c2 #9467bd #ff7f0e #2ca02c #17becf " . \
  "#c49c94 #000080 #d62728 #000000 #555555 #aaaaaa"
padded(m) = strstrt(m, "-padded") > 0
cube(m) = strstrt(m, "-cube") > 0
base(m) = padded(m) ? m[1:strstrt(m, "-padded") - 1] : (cube(m) ? m[1:strstrt(m, "-cube") - 1] : m)
index_of(m) = sum [i = 1:words(names)] (word(names, i) eq base(m) ? i : 0)
colour(m) = index_of(m) > 0 ? word(colours, index_of(m)) : "#000000"
dashes(m) = padded(m) ? 3 : (cube(m) ? 4 : (strstrt(m, "adaptive") > 0 ? 2 : 1))
marker(m) = padded(m) ? 6 : (cube(m) ? 4 : 7)
if (term eq "svg") { set terminal svg size 1500,1850 dynamic font "DejaVu Sans,11"; ext = ".svg" } \
else { set terminal pngcairo size 1500,1850 font "DejaVu Sans,11"; ext = ".png" }

scenes = "wagon_wheel slow_wheel picket_fence checkerboard"
methods = system("tail -n +2 ".csv." | cut -d, -f3 | awk '!seen[$0]++' | tr '\n' ' '")
# Column numbers of the CSV.
c_scene = 1; c_method = 3; c_spp = 8; c_angle = 9; c_frames = 12; c_wall = 14; c_rmse = 18
c_flicker = 20
row(s, m) = strcol(c_scene) eq s && strcol(c_method) eq m && column(c_angle) == 360
per_frame(s, m) = row(s, m) ? column(c_wall) / column(c_frames) : NaN
# Least-squares slope of log RMSE against log samples per pixel for one scene and method.
slope(s, m) = real(system(sprintf( \
  "awk -F, -v s=%s -v m=%s '$1==s && $3==m && $9==360 && $18>0 {x=log($8); y=log($18); n++; " . \
  "sx+=x; sy+=y; sxx+=x*x; sxy+=x*y} END {d=n*sxx-sx*sx; print (n>1 && d!=0) ? (n*sxy-sx*sy)/d : 0}' %s", \
  s, m, csv)))

# "budget" is the seconds chart for the small budgets (2 to 30 ms a frame), where the winners of
# docs/performance.md's table are too close to read off the full range.
do for [chart in "seconds budget samples flicker"] {
  set output out."_".chart.ext
  set multiplot layout 4,1 title (chart eq "flicker" ? \
    "Flicker (frame-to-frame error change) against seconds per frame" : \
    (chart eq "budget" ? "RMSE against the reference at small budgets (2-30 ms a frame)" : \
    "RMSE against the reference, by ".(chart eq "samples" ? "samples per pixel" : "seconds per frame"))) \
    font ",14"
  if (chart eq "budget") {
    set xrange [0.002:0.03]; set yrange [0.003:0.2]
    set xtics ("2 ms" 0.002, "5 ms" 0.005, "10 ms" 0.01, "20 ms" 0.02, "30 ms" 0.03)
  } else {
    set xrange [*:*]; set yrange [*:*]; set xtics autofreq
  }
  do for [s in scenes] {
    set title s noenhanced
    # The legend beside the panel, once for the charts whose legend is the same for every scene
    # (the samples chart's carries each scene's slopes); every panel keeps the same width.
    set lmargin at screen 0.07
    set rmargin at screen 0.76
    if (chart eq "samples" || s eq word(scenes, 1)) { set key at screen 0.99, graph 1 right top spacing 0.8 samplen 2.5 font ",9" } \
    else { unset key }
    set xlabel (chart eq "samples" ? "samples per pixel" : "seconds per frame (2 threads)")
    set ylabel (chart eq "flicker" ? "flicker" : "RMSE")
    if (chart eq "seconds" || chart eq "budget") {
      plot for [i = 1:words(methods)] csv \
        using (per_frame(s, word(methods, i))):(row(s, word(methods, i)) ? column(c_rmse) : NaN) \
        with linespoints lw 1.5 ps 0.5 lc rgb colour(word(methods, i)) pt marker(word(methods, i)) dt dashes(word(methods, i)) title word(methods, i)
    }
    if (chart eq "samples") {
      plot for [i = 1:words(methods)] csv \
        using (row(s, word(methods, i)) ? column(c_spp) : NaN):(row(s, word(methods, i)) ? column(c_rmse) : NaN) \
        with linespoints lw 1.5 ps 0.5 lc rgb colour(word(methods, i)) pt marker(word(methods, i)) dt dashes(word(methods, i)) \
        title sprintf("%s (slope %.2f)", word(methods, i), slope(s, word(methods, i)))
    }
    if (chart eq "flicker") {
      plot for [i = 1:words(methods)] csv \
        using (per_frame(s, word(methods, i))):(row(s, word(methods, i)) ? column(c_flicker) : NaN) \
        with linespoints lw 1.5 ps 0.5 lc rgb colour(word(methods, i)) pt marker(word(methods, i)) dt dashes(word(methods, i)) title word(methods, i)
    }
  }
  unset multiplot
}
