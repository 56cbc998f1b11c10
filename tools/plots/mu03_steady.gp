# mu03_steady.gp - docs/img/mu03_steady.png: scenario b (mu = 0.3, shaft
# 4 deg forward), the last three revolutions of an nrev-revolution run
# against the azimuth of blade 1: root pitch, tip flap, Fz (with the
# aerodynamic thrust, CSV column thrust_N, for comparison), Mx, My.
# Run by tools/plots/figures.sh, which sets datadir, outdir, spr, nrev.
if (!exists("datadir")) datadir = '/tmp'
if (!exists("outdir")) outdir = 'docs/img'
if (!exists("spr")) spr = 60
if (!exists("nrev")) nrev = 200
f = datadir.'/b.csv'
set datafile separator comma
set datafile columnheaders
if (!exists("plotdir")) plotdir = 'tools/plots'
load plotdir.'/harmonic.gp'
wrap(ph) = ph < 0 ? ph + 360 : ph
from = (nrev - 3) * spr                  # psi = 0 of the third revolution from the end
last_from = (nrev - 1) * spr             # harmonics over the last revolution
az(s) = (s - from) * 360.0 / spr
sel(s, v) = s >= from ? v : NaN

eval harmonic(f, 'column("pitch1_deg")', 0, "P0")
eval harmonic(f, 'column("pitch1_deg")', 1, "P1")
eval harmonic(f, '1e3 * column("tip_flap1_m")', 0, "W0")
eval harmonic(f, '1e3 * column("tip_flap1_m")', 1, "W1")
eval harmonic(f, '1e3 * column("tip_flap1_m")', 2, "W2")
eval harmonic(f, '1e3 * column("tip_flap1_m")', 3, "W3")
eval harmonic(f, 'column("fz_N")', 0, "Z0")
eval harmonic(f, 'column("fz_N")', 4, "Z4")
eval harmonic(f, 'column("fz_N")', 8, "Z8")
eval harmonic(f, 'column("thrust_N")', 4, "T4")
eval harmonic(f, 'column("mx_Nm")', 0, "X0")
eval harmonic(f, 'column("mx_Nm")', 4, "X4")
eval harmonic(f, 'column("my_Nm")', 0, "Y0")
eval harmonic(f, 'column("my_Nm")', 4, "Y4")
print sprintf("mu03_steady: pitch %.2f deg + %.3f deg 1/rev (phase %.1f); tip flap %.2f mm mean, 1/rev %.2f (%.0f deg), 2/rev %.2f, 3/rev %.2f mm", P0_amp, P1_amp, P1_phase, W0_amp, W1_amp, W1_phase, W2_amp, W3_amp)
print sprintf("mu03_steady: Fz %.1f N, 4/rev %.1f N, 8/rev %.1f N; Mx %.1f N m, 4/rev %.1f; My %.1f N m, 4/rev %.1f", Z0_amp, Z4_amp, Z8_amp, X0_amp, X4_amp, Y0_amp, Y4_amp)
print sprintf("mu03_steady: aerodynamic thrust (column thrust_N) 4/rev %.1f N (hub Fz %.1f N)", T4_amp, Z4_amp)

set terminal pngcairo size 1000,1250 font ",11"
set output outdir.'/mu03_steady.png'
set multiplot layout 5,1 margins 0.11,0.97,0.055,0.93 spacing 0,0.012 \
    title sprintf("Scenario b: mu = 0.3, shaft 4 deg forward, theta_0 = 8, theta_{1c} = 1.5, theta_{1s} = -4 deg (open loop)\nrevolutions %d-%d of a %d-revolution run (float build); harmonics over the last revolution", nrev - 2, nrev, nrev)
set grid
set xrange [0:1080]
set xtics 90
set mxtics 3
set format x ""
set key right top opaque box
set offsets 0, 0, graph 0.25, graph 0.04
do for [k = 1:2] { set arrow k from 360 * k, graph 0 to 360 * k, graph 1 nohead lw 1.5 lc rgb "gray50" back }

set ylabel "root pitch, blade 1 [deg]"
plot f using (az(column("step"))):(sel(column("step"), column("pitch1_deg"))) with lines lw 2 lc rgb "black" \
     title sprintf("blade 1 root pitch: %.2f + %.2f cos(psi - %.1f deg)", P0_amp, P1_amp, wrap(P1_phase))

set ylabel "tip flap w, blade 1 [mm]"
plot f using (az(column("step"))):(sel(column("step"), 1e3 * column("tip_flap1_m"))) with lines lw 2 lc rgb "#0060ad" \
     title sprintf("blade 1 tip flap: mean %.1f, 1/rev %.1f (max at %.0f deg), 2/rev %.1f, 3/rev %.2f mm", W0_amp, W1_amp, wrap(W1_phase), W2_amp, W3_amp)

set ylabel "F_z, thrust [N]"
plot f using (az(column("step"))):(sel(column("step"), column("thrust_N"))) with lines lw 1 lc rgb "#a0a0a0" \
     title sprintf("aerodynamic thrust (column thrust\\_N, blade-element sums): 4/rev %.0f N", T4_amp), \
     f using (az(column("step"))):(sel(column("step"), column("fz_N"))) with lines lw 2 lc rgb "#dd181f" \
     title sprintf("hub F_z (balance): mean %.0f N, 4/rev %.0f N, 8/rev %.0f N", Z0_amp, Z4_amp, Z8_amp)

set ylabel "M_x [N m]"
plot f using (az(column("step"))):(sel(column("step"), column("mx_Nm"))) with lines lw 2 lc rgb "#009e73" \
     title sprintf("hub roll moment M_x: mean %.0f N m, 4/rev %.0f N m", X0_amp, X4_amp)

set format x "%g"
set xlabel "azimuth of blade 1 [deg] (0 = downstream, 90 = advancing side)"
set ylabel "M_y [N m]"
plot f using (az(column("step"))):(sel(column("step"), column("my_Nm"))) with lines lw 2 lc rgb "#9400d3" \
     title sprintf("hub pitch moment M_y: mean %.0f N m, 4/rev %.0f N m", Y0_amp, Y4_amp)
unset multiplot
