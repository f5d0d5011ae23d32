# Spoke contrast against true wheel speed, measured by `shutter analyze wheel` on the
# demonstration's renders, over the shutters' transfer functions: a one-frame box passes the
# spoke harmonic at kω with |sinc(kω/F)|, a tent over two frames with sinc², both relative to
# the instantaneous render's level c0. Called by scripts/demo.sh with dir, out and c0 set.
set terminal pngcairo size 1000,560 font "DejaVu Sans,11"
set output out
set datafile separator ","
set key bottom left box opaque
set grid
set xlabel "true speed (rev/s)"
set ylabel "spoke contrast (dB)"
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
     dir."/jittered.csv" using 2:6 every ::1 with points pt 9 ps 0.6 lc rgb "#1f77b4" title "360° box, joint jittered 16 spp", \
     dir."/tent.csv" using 2:6 every ::1 with points pt 13 ps 0.6 lc rgb "#2ca02c" title "tent over 2 frames, joint jittered 16 spp"
