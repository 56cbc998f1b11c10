# hart_3rev.gp - docs/img/hart_3rev.png: scenarios c (HART-II-like descent,
# baseline controls) and d (c with a 3/rev root pitch input of 0.8 deg, phase
# 300 deg), the last revolution of nrev-revolution runs, against the azimuth
# of blade 1: root pitch, elastic tip torsion, tip flap, root flap moment.
# Run by tools/plots/figures.sh, which sets datadir, outdir, spr, nrev.
if (!exists("datadir")) datadir = '/tmp'
if (!exists("outdir")) outdir = 'docs/img'
if (!exists("spr")) spr = 60
if (!exists("nrev")) nrev = 200
if (!exists("plotdir")) plotdir = 'tools/plots'
fc = datadir.'/c.csv'
fd = datadir.'/d.csv'
set datafile separator comma
set datafile columnheaders
load plotdir.'/harmonic.gp'
wrap(ph) = ph < 0 ? ph + 360 : ph
from = (nrev - 1) * spr                  # psi = 0 of the last revolution
last_from = from
az(s) = (s - from) * 360.0 / spr
sel(s, v) = s >= from ? v : NaN

do for [cs in "c d"] {
    file = datadir.'/'.cs.'.csv'
    eval harmonic(file, 'column("tip_tor1_deg")', 3, cs."T3")
    eval harmonic(file, '1e3 * column("tip_flap1_m")', 1, cs."W1")
    eval harmonic(file, '1e3 * column("tip_flap1_m")', 3, cs."W3")
    eval harmonic(file, 'column("m_flap1_Nm")', 3, cs."M3")
    eval harmonic(file, 'column("fz_N")', 0, cs."Z0")
    eval harmonic(file, 'column("fz_N")', 4, cs."Z4")
    eval harmonic(file, 'column("mx_Nm")', 4, cs."X4")
    eval harmonic(file, 'column("my_Nm")', 4, cs."Y4")
    stats file using (sel(column("step"), 1e3 * column("tip_flap1_m"))) name cs."W" nooutput
    stats file using (sel(column("step"), column("m_flap1_Nm"))) name cs."M" nooutput
}
print sprintf("hart_3rev: c / d: tip torsion 3/rev %.3f / %.3f deg (phase %.0f); tip flap 1/rev %.2f / %.2f mm, 3/rev %.2f / %.2f mm, p-p %.1f / %.1f mm", \
    cT3_amp, dT3_amp, wrap(dT3_phase), cW1_amp, dW1_amp, cW3_amp, dW3_amp, cW_max - cW_min, dW_max - dW_min)
print sprintf("hart_3rev: c / d: root flap moment 3/rev %.1f / %.1f N m, p-p %.0f / %.0f N m; thrust %.0f / %.0f N; 4/rev Fz %.0f / %.0f N, Mx %.0f / %.0f, My %.0f / %.0f N m", \
    cM3_amp, dM3_amp, cM_max - cM_min, dM_max - dM_min, cZ0_amp, dZ0_amp, cZ4_amp, dZ4_amp, cX4_amp, dX4_amp, cY4_amp, dY4_amp)

tc = "c: baseline (theta_0 3.8, theta_{1c} 1.92, theta_{1s} -1.34 deg)"
td = "d: baseline + 0.8 deg cos(3 psi - 300 deg)"
set terminal pngcairo size 1000,1200 font ",11"
set output outdir.'/hart_3rev.png'
set multiplot layout 4,1 margins 0.11,0.97,0.06,0.91 spacing 0,0.012 \
    title sprintf("Scenarios c and d: HART-II-like descent, mu = 0.15, shaft 5.3 deg aft, open loop\nrevolution %d of %d-revolution runs (float build); hub 4/rev F_z %.0f -> %.0f N, M_x %.0f -> %.0f N m, M_y %.0f -> %.0f N m (c -> d)", \
    nrev, nrev, cZ4_amp, dZ4_amp, cX4_amp, dX4_amp, cY4_amp, dY4_amp)
set grid
set xrange [0:360]
set xtics 30
set mxtics 3
set format x ""
set key right top opaque box
set offsets 0, 0, graph 0.35, graph 0.04
lc_c = "#0060ad"; lc_d = "#dd181f"

set ylabel "root pitch, blade 1 [deg]"
plot fc using (az(column("step"))):(sel(column("step"), column("pitch1_deg"))) with lines lw 2 lc rgb lc_c title tc, \
     fd using (az(column("step"))):(sel(column("step"), column("pitch1_deg"))) with lines lw 2 lc rgb lc_d title td

set ylabel "elastic tip torsion [deg]"
plot fc using (az(column("step"))):(sel(column("step"), column("tip_tor1_deg"))) with lines lw 2 lc rgb lc_c title sprintf("c: 3/rev %.2f deg", cT3_amp), \
     fd using (az(column("step"))):(sel(column("step"), column("tip_tor1_deg"))) with lines lw 2 lc rgb lc_d title sprintf("d: 3/rev %.2f deg, phase %.0f deg (nose up +)", dT3_amp, wrap(dT3_phase))

set ylabel "tip flap w, blade 1 [mm]"
plot fc using (az(column("step"))):(sel(column("step"), 1e3 * column("tip_flap1_m"))) with lines lw 2 lc rgb lc_c title sprintf("c: 1/rev %.1f mm, 3/rev %.1f mm, peak-to-peak %.1f mm", cW1_amp, cW3_amp, cW_max - cW_min), \
     fd using (az(column("step"))):(sel(column("step"), 1e3 * column("tip_flap1_m"))) with lines lw 2 lc rgb lc_d title sprintf("d: 1/rev %.1f mm, 3/rev %.1f mm, peak-to-peak %.1f mm", dW1_amp, dW3_amp, dW_max - dW_min)

set format x "%g"
set xlabel "azimuth of blade 1 [deg] (0 = downstream, 90 = advancing side)"
set ylabel "root flap moment, blade 1 [N m]"
plot fc using (az(column("step"))):(sel(column("step"), column("m_flap1_Nm"))) with lines lw 2 lc rgb lc_c title sprintf("c: 3/rev %.0f N m, peak-to-peak %.0f N m", cM3_amp, cM_max - cM_min), \
     fd using (az(column("step"))):(sel(column("step"), column("m_flap1_Nm"))) with lines lw 2 lc rgb lc_d title sprintf("d: 3/rev %.0f N m, peak-to-peak %.0f N m", dM3_amp, dM_max - dM_min)
unset multiplot
