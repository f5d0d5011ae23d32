# Apparent against true wheel speed, measured by `shutter analyze wheel` on the demonstration's
# renders, over the aliasing prediction; only where the spokes are readable (CSV column 8),
# since below the noise the phase, and so the speed, is noise. Called by scripts/demo.sh with dir set to where the
# CSVs are and out to the PNG to write.
set terminal pngcairo size 1120,560 font "DejaVu Sans,11"
set output out
set datafile separator ","
# The legend beside the plot, off the data.
set key outside right top vertical box width -4
set grid
set xlabel "true speed (rev/s)"
set ylabel "apparent speed (rev/s)"
set title "Wagon wheel, 8 spokes at 24 fps: measured apparent speed (points, where the spokes\nstand above the analyser's noise) and the alias prediction (line)"
set xrange [0:7.5]
set yrange [-2:2]
spokes = 8.0
fps = 24.0
alias(w) = (spokes * w - fps * floor(spokes * w / fps + 0.5)) / spokes
set samples 2000
plot alias(x) with lines lw 2 lc rgb "#888888" title "prediction: (kw - F round(kw/F)) / k", \
     dir."/instantaneous.csv" using 2:($8 > 0 ? $4 : 1/0) every ::1 with points pt 7 ps 0.6 lc rgb "#d62728" title "instantaneous, 1 spp", \
     dir."/regular.csv" using 2:($8 > 0 ? $4 : 1/0) every ::1 with points pt 5 ps 0.5 lc rgb "#ff7f0e" title "360° box, regular 16 spp", \
     dir."/sobol.csv" using 2:($8 > 0 ? $4 : 1/0) every ::1 with points pt 9 ps 0.6 lc rgb "#1f77b4" title "360° box, 16 spp", \
     dir."/tent.csv" using 2:($8 > 0 ? $4 : 1/0) every ::1 with points pt 13 ps 0.6 lc rgb "#2ca02c" title "tent, 2 frames, 16 spp"
