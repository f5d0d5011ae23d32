# Charts of `shutter bench` (scripts/bench.sh calls this): for each scene, error against time,
# error against samples with each method's fitted slope in its legend, and flicker against
# time, log-log, one line per method, at the 360-degree shutter. Variables: csv (input),
# out (output prefix), term ("png" or "svg").
set datafile separator ","
set logscale xy
set grid
set key outside right top noenhanced
set termoption noenhanced
# Distinct colours for up to 16 methods; adaptive methods also get dashes (by name, below).
set linetype cycle 16
array palette[16] = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", \
  "#e377c2", "#7f7f7f", "#bcbd22", "#17becf", "#000000", "#aec7e8", "#ffbb78", "#98df8a", \
  "#ff9896", "#c5b0d5"]
do for [i = 1:16] { set linetype i lc rgb palette[i] lw 1.5 pt 7 ps 0.5 }
if (term eq "svg") { set terminal svg size 1500,1400 dynamic font "DejaVu Sans,11"; ext = ".svg" } \
else { set terminal pngcairo size 1500,1400 font "DejaVu Sans,11"; ext = ".png" }

scenes = "wagon_wheel picket_fence checkerboard"
methods = system("tail -n +2 ".csv." | cut -d, -f3 | awk '!seen[$0]++' | tr '\n' ' '")
dashes(m) = (strstrt(m, "adaptive") > 0) ? 2 : 1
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

do for [chart in "seconds samples flicker"] {
  set output out."_".chart.ext
  set multiplot layout 3,1 title (chart eq "flicker" ? \
    "Flicker (frame-to-frame error change) against seconds per frame" : \
    "RMSE against the reference, by ".(chart eq "seconds" ? "seconds per frame" : "samples per pixel")) \
    font ",14"
  do for [s in scenes] {
    set title s noenhanced
    set xlabel (chart eq "samples" ? "samples per pixel" : "seconds per frame (2 threads)")
    set ylabel (chart eq "flicker" ? "flicker" : "RMSE")
    if (chart eq "seconds") {
      plot for [i = 1:words(methods)] csv \
        using (per_frame(s, word(methods, i))):(row(s, word(methods, i)) ? column(c_rmse) : NaN) \
        with linespoints lt i dt dashes(word(methods, i)) title word(methods, i)
    }
    if (chart eq "samples") {
      plot for [i = 1:words(methods)] csv \
        using (row(s, word(methods, i)) ? column(c_spp) : NaN):(row(s, word(methods, i)) ? column(c_rmse) : NaN) \
        with linespoints lt i dt dashes(word(methods, i)) \
        title sprintf("%s (slope %.2f)", word(methods, i), slope(s, word(methods, i)))
    }
    if (chart eq "flicker") {
      plot for [i = 1:words(methods)] csv \
        using (per_frame(s, word(methods, i))):(row(s, word(methods, i)) ? column(c_flicker) : NaN) \
        with linespoints lt i dt dashes(word(methods, i)) title word(methods, i)
    }
  }
  unset multiplot
}
