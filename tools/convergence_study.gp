# Plots of the convergence study (RK4, dopri5, ros34pw2) (tools/convergence_study.sh sets `data`
# and `out`). Columns of the .dat files: 1 DT or tol, 2 evaluations,
# 8 peak error as reported, 11 peak error refined between steps, 13 ground
# error as reported, 15 ground error refined, 16 ok.
set terminal pngcairo size 1400,1000 font ",11"
set output out
set multiplot layout 2,2 title "paraload: sample deck, manual equations (reference: RK4, DT = 0.0005 s)"
set logscale xy
set grid
set format y "10^{%L}"
set key bottom left
eps = 1e-13
ok(c) = (column(16) > 0 ? column(c) + eps : 1/0)

set title "Peak riser tension, first reefing stage (14 s)"
set xlabel "right-hand-side evaluations"
set ylabel "relative error of the peak tension"
plot data."/sample_rk4.dat" using 2:(ok(8)) with linespoints pt 7 title "RK4, peak at the steps", \
     data."/sample_rk4.dat" using 2:(ok(11)) with linespoints pt 6 title "RK4, peak refined between steps", \
     data."/sample_dopri5.dat" using 2:(ok(8)) with linespoints pt 5 title "dopri5, located peak", \
     data."/sample_ros34pw2.dat" using 2:(ok(8)) with linespoints pt 9 title "ros34pw2, located peak", \
     1e-3 with lines dt 2 lc rgb "gray" title "0.1 %"

set title "Peak riser tension, full descent (to Z = 0)"
plot data."/descent_rk4.dat" using 2:(ok(8)) with linespoints pt 7 title "RK4, peak at the steps", \
     data."/descent_rk4.dat" using 2:(ok(11)) with linespoints pt 6 title "RK4, peak refined between steps", \
     data."/descent_dopri5.dat" using 2:(ok(8)) with linespoints pt 5 title "dopri5, located peak", \
     data."/descent_ros34pw2.dat" using 2:(ok(8)) with linespoints pt 9 title "ros34pw2, located peak", \
     1e-3 with lines dt 2 lc rgb "gray" title "0.1 %"

set title "Ground-contact time, full descent"
set ylabel "relative error of the ground-contact time"
plot data."/descent_rk4.dat" using 2:(ok(13)) with linespoints pt 7 title "RK4, first step below HHH", \
     data."/descent_rk4.dat" using 2:(ok(15)) with linespoints pt 6 title "RK4, interpolated", \
     data."/descent_dopri5.dat" using 2:(ok(13)) with linespoints pt 5 title "dopri5, located", \
     data."/descent_ros34pw2.dat" using 2:(ok(13)) with linespoints pt 9 title "ros34pw2, located", \
     5e-4 with lines dt 2 lc rgb "gray" title "0.05 %"

set title "Error against the step or the tolerance"
set xlabel "RK4: DT [s]; dopri5, ros34pw2: rtol = atol"
set ylabel "relative error"
set key top left
plot data."/sample_rk4.dat" using 1:(ok(11)) with linespoints pt 6 title "RK4 (refined peak), 14 s", \
     data."/sample_dopri5.dat" using 1:(ok(8)) with linespoints pt 5 title "dopri5, 14 s", \
     data."/descent_dopri5.dat" using 1:(ok(13)) with linespoints pt 4 title "dopri5, ground contact", \
     data."/sample_ros34pw2.dat" using 1:(ok(8)) with linespoints pt 9 title "ros34pw2, 14 s", \
     data."/descent_ros34pw2.dat" using 1:(ok(13)) with linespoints pt 8 title "ros34pw2, ground contact"
unset multiplot
