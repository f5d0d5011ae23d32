# The speed axis of `shutter convergence --speeds` (docs/sampling.md, Space and time together):
# for each pattern, the moving bar's MSE at 64 points against its speed, log-log, one line per
# space-time mode. Speed 0 (a still bar) is drawn at 0.25. Variables: csv (input), out (output
# prefix), term ("png" or "svg").
set datafile separator ","
set logscale xy
set grid
set key top right noenhanced font ",9"
set termoption noenhanced
if (term eq "svg") { set terminal svg size 1500,1100 dynamic font "DejaVu Sans,11"; ext = ".svg" } \
else { set terminal pngcairo size 1500,1100 font "DejaVu Sans,11"; ext = ".png" }
set output out.ext
patterns = system("tail -n +2 ".csv." | cut -d, -f1 | awk '!seen[$0]++' | tr '\n' ' '")
modes = "motion cube padded"
colours = "#d62728 #1f77b4 #7f7f7f"
x(speed) = speed > 0 ? speed : 0.25
set xtics ("0" 0.25, "0.5" 0.5, "1" 1, "2" 2, "4" 4, "8" 8, "16" 16, "32" 32, "64" 64)
set xrange [0.2:80]
# mse_64, the third count from --n-min 16.
c_mse = 8
set multiplot layout 3,4 title "Moving bar, 64 points: MSE against speed (sample-domain widths per shutter)" font ",14"
do for [p in patterns] {
  set title p
  plot for [i = 1:words(modes)] csv \
    using (strcol(1) eq p && strcol(2) eq word(modes, i) ? x(column(3)) : NaN):(column(c_mse)) \
    with linespoints lw 2 pt 7 ps 0.6 lc rgb word(colours, i) title word(modes, i)
}
unset multiplot
