# The chart of `shutter bench --alternatives` (scripts/bench.sh --alternatives calls this): for
# each scene, RMSE (top) and flicker (bottom) against the exact reference against how far the
# scene moves a frame, one line for vector blur, one for TAA and one for supersampling at each
# sample count. Variables: csv (input), out (output prefix), term ("png" or "svg").
set datafile separator ","
set logscale y
set grid
set key outside right noenhanced font ",9"
if (term eq "svg") { set terminal svg size 1400,1000 dynamic font "DejaVu Sans,11"; ext = ".svg" } \
else { set terminal pngcairo size 1400,1000 font "DejaVu Sans,11"; ext = ".png" }
set termoption noenhanced
set output out.ext
scenes = "benchmark_wheel picket_fence"
units = "degrees spacings"
counts = "1 2 4 8 16 32"
# The rows of scene s and method m (and spp n, where given), in the CSV's order: columns
# scene, motion_per_frame, unit, method, spp, seconds_per_frame, rmse, flicker.
rows(s, m, n) = sprintf("< awk -F, '$1 == \"%s\" && $4 == \"%s\"%s' %s", s, m, \
                        n eq "" ? "" : " && $5 == ".n, csv)
set multiplot layout 2,2 title "Vector blur and TAA against supersampling (180-degree shutter, frames 16-23)" font ",14"
do for [c = 7:8] {
  do for [k = 1:2] {
    s = word(scenes, k)
    set title s.(c == 7 ? ": RMSE against exact" : ": flicker against exact")
    set xlabel word(units, k)." a frame"
    set ylabel (c == 7 ? "RMSE" : "flicker")
    plot for [n in counts] rows(s, "supersampling", n) using 2:c \
           with linespoints lw 1 pt 6 ps 0.5 lc rgb "#999999" dt 2 title "supersampling ".n." spp", \
         rows(s, "vector blur 4 spp", "") using 2:c \
           with linespoints lw 2.5 pt 7 ps 0.8 lc rgb "#d62728" title "vector blur 4 spp", \
         rows(s, "TAA 1 spp", "") using 2:c \
           with linespoints lw 2.5 pt 7 ps 0.8 lc rgb "#1f77b4" title "TAA 1 spp"
  }
}
unset multiplot
