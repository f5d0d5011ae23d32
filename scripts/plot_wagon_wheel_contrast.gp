# Spoke contrast against true wheel speed, measured by `shutter analyze wheel` on the
# demonstration's renders, over the shutters' transfer functions: a one-frame box passes the
# spoke harmonic at kω with |sinc(kω/F)|, a tent over two frames with sinc², both relative to
# the instantaneous render's level c0. Called by scripts/demo.sh with dir, out and c0 set.
set terminal pngcairo size 1120,560 font "DejaVu Sans,11"
set output out
set datafile separator ","
# The legend beside the plot, off the data.
set key outside right top vertical box width -4
set grid
set xlabel "true speed (rev/s)"
set ylabel "spoke contrast (dB of a modulation depth of 1)"
set title "Wagon wheel, 8 spokes at 24 fps: how visible the (aliased) spokes are"
set xrange [0:7.5]
set yrange [-50:10]
spokes = 8.0
fps = 24.0
sinc(u) = u == 0 ? 1 : sin(pi * u) / (pi * u)
db(v) = 20 * log10(abs(v) + 1e-9)
set samples 2000
plot c0 + db(sinc(spokes * x / fps)) with lines lw 2 lc rgb "#1f77b4" dt 2 title "box, one frame: |sinc(kw/F)|", \
     c0 + db(sinc(spokes * x / fps)**2) with lines lw 2 lc rgb "#2ca02c" dt 2 title "tent, two frames: sinc(kw/F)^2", \
     dir."/instantaneous.csv" using 2:6 every ::1 with points pt 7 ps 0.6 lc rgb "#d62728" title "instantaneous, 1 spp", \
     dir."/regular.csv" using 2:6 every ::1 with points pt 5 ps 0.5 lc rgb "#ff7f0e" title "360° box, regular 16 spp", \
     dir."/sobol.csv" using 2:6 every ::1 with points pt 9 ps 0.6 lc rgb "#1f77b4" title "360° box, 16 spp", \
     dir."/tent.csv" using 2:6 every ::1 with points pt 13 ps 0.6 lc rgb "#2ca02c" title "tent, 2 frames, 16 spp", \
     dir."/sobol.csv" using 2:7 every ::1 with points pt 1 ps 0.4 lc rgb "#aaaaaa" title "analyser's noise (360° box)"
