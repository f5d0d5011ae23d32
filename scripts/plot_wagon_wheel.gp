# Apparent against true wheel speed, measured by `shutter analyze wheel` on the demonstration's
# renders, over the aliasing prediction. Called by scripts/demo.sh with dir set to where the
# CSVs are and out to the PNG to write.
set terminal pngcairo size 1000,560 font "DejaVu Sans,11"
set output out
set datafile separator ","
set key top left box opaque
set grid
set xlabel "true speed (rev/s)"
set ylabel "apparent speed (rev/s)"
set title "Wagon wheel, 8 spokes at 24 fps: measured apparent speed (points) and the alias prediction (line)"
set xrange [0:7.5]
set yrange [-2:2]
spokes = 8.0
fps = 24.0
alias(w) = (spokes * w - fps * floor(spokes * w / fps + 0.5)) / spokes
set samples 2000
plot alias(x) with lines lw 2 lc rgb "#888888" title "prediction: (kw - F round(kw/F)) / k", \
     dir."/instantaneous.csv" using 2:4 every ::1 with points pt 7 ps 0.6 lc rgb "#d62728" title "instantaneous, 1 spp", \
     dir."/regular.csv" using 2:4 every ::1 with points pt 5 ps 0.5 lc rgb "#ff7f0e" title "360° box, regular 16 spp", \
     dir."/jittered.csv" using 2:4 every ::1 with points pt 9 ps 0.6 lc rgb "#1f77b4" title "360° box, joint jittered 16 spp", \
     dir."/tent.csv" using 2:4 every ::1 with points pt 13 ps 0.6 lc rgb "#2ca02c" title "tent over 2 frames, joint jittered 16 spp"
