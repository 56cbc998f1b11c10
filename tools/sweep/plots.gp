# plots.gp - the standard plots of a sweep (tools/sweep/sweep writes the data
# with plotdata.awk and sets the variables):
#   outdir/power.png     shaft power against mu
#   outdir/controls.png  theta_0, theta_1c, theta_1s (and alpha_s in propulsive trim) against mu
#   outdir/hub_4rev.png  4/rev amplitudes of the balance Fz, Mx, My against mu
# One curve per series (index i-1 of datafile, title T[i]).
# Variables: datafile, outdir, nser, array T[nser], subtitle, propulsive (0/1).
# Columns: 1 mu, 2 power (W), 3..6 theta_0, theta_1c, theta_1s, alpha_s (deg),
# 7 Fz 4/rev (N), 8 Mx 4/rev, 9 My 4/rev (N m).
set terminal pngcairo size 900,650 font ",11"
set grid
set key outside right top
set xlabel "advance ratio μ = V / (Ω R)"
set datafile missing "nan"

set output outdir."/power.png"
set title "Shaft power\n{/*0.8 ".subtitle."}"
set ylabel "power (kW)"
plot for [i=1:nser] datafile index (i-1) using 1:($2/1000) with linespoints lw 2 pt 7 title T[i]

set terminal pngcairo size 900,(propulsive ? 1150 : 900) font ",11"
set output outdir."/controls.png"
set multiplot layout (propulsive ? 4 : 3),1 title "Controls\n{/*0.8 ".subtitle."}"
unset title
set ylabel "θ_0 (deg)"
plot for [i=1:nser] datafile index (i-1) using 1:3 with linespoints lw 2 pt 7 title T[i]
set ylabel "θ_{1c} (deg)"
plot for [i=1:nser] datafile index (i-1) using 1:4 with linespoints lw 2 pt 7 title T[i]
set ylabel "θ_{1s} (deg)"
plot for [i=1:nser] datafile index (i-1) using 1:5 with linespoints lw 2 pt 7 title T[i]
if (propulsive) {
    set ylabel "α_s (deg)"
    plot for [i=1:nser] datafile index (i-1) using 1:6 with linespoints lw 2 pt 7 title T[i]
}
unset multiplot

set terminal pngcairo size 900,900 font ",11"
set output outdir."/hub_4rev.png"
set multiplot layout 3,1 title "4/rev hub loads (balance, amplitude over the last revolution)\n{/*0.8 ".subtitle."}"
set ylabel "F_z 4/rev (N)"
plot for [i=1:nser] datafile index (i-1) using 1:7 with linespoints lw 2 pt 7 title T[i]
set ylabel "M_x 4/rev (N m)"
plot for [i=1:nser] datafile index (i-1) using 1:8 with linespoints lw 2 pt 7 title T[i]
set ylabel "M_y 4/rev (N m)"
plot for [i=1:nser] datafile index (i-1) using 1:9 with linespoints lw 2 pt 7 title T[i]
unset multiplot
