# collective_step.gp - docs/img/collective_step.png: scenario a (hover,
# collective 8 -> 9 deg at step_rev revolutions), blade 1 root pitch and tip
# flap, the aerodynamic thrust (CSV column thrust_N: the blade-element sums,
# which drive the inflow) with the balance Fz (column fz_N: the hub shear, which
# also carries the blades' flap inertia), mean induced velocity, against
# revolutions (seconds on top).
# Run by tools/plots/figures.sh, which sets datadir, outdir, spr, nrev, step_rev.
if (!exists("datadir")) datadir = '/tmp'
if (!exists("outdir")) outdir = 'docs/img'
if (!exists("spr")) spr = 60
if (!exists("nrev")) nrev = 40
if (!exists("step_rev")) step_rev = 10
rev_hz = 1050.0 / 60.0            # rotor speed 1050 rpm
rho = 1.225; R = 2.0; A = pi * R**2
x0 = step_rev - 2; x1 = step_rev + 15
f = datadir.'/a.csv'
set datafile separator comma
set datafile columnheaders
rev(s) = s / spr

# key numbers: the revolution before the step (the step at step_rev itself
# is the first of the ramp, so it is left out), the last five revolutions,
# the peaks
pre(s) = rev(s) > step_rev - 1 && rev(s) < step_rev
stats f using (pre(column("step")) ? column("thrust_N") : NaN) name "T0" nooutput
stats f using (rev(column("step")) > nrev - 5 ? column("thrust_N") : NaN) name "T1" nooutput
stats f using (rev(column("step"))):(column("thrust_N")) name "TP" nooutput
stats f using (pre(column("step")) ? column("fz_N") : NaN) name "Z0" nooutput
stats f using (rev(column("step")) > nrev - 5 ? column("fz_N") : NaN) name "Z1" nooutput
stats f using (rev(column("step"))):(column("fz_N")) name "ZP" nooutput
stats f using (pre(column("step")) ? column("v0_m_s") : NaN) name "V0" nooutput
stats f using (rev(column("step")) > nrev - 5 ? column("v0_m_s") : NaN) name "V1" nooutput
stats f using (pre(column("step")) ? 1e3*column("tip_flap1_m") : NaN) name "W0" nooutput
stats f using (rev(column("step")) > nrev - 5 ? 1e3*column("tip_flap1_m") : NaN) name "W1" nooutput
stats f using (rev(column("step"))):(1e3*column("tip_flap1_m")) name "WP" nooutput
print sprintf("collective_step: aerodynamic thrust %.1f N -> peak %.1f N at %.2f rev -> mean of the last 5 rev %.1f N", T0_mean, TP_max_y, TP_pos_max_y, T1_mean)
print sprintf("collective_step: balance Fz %.1f N -> peak %.1f N at %.2f rev -> mean of the last 5 rev %.1f N", Z0_mean, ZP_max_y, ZP_pos_max_y, Z1_mean)
print sprintf("collective_step: v0 %.3f -> %.3f m/s; tip flap %.2f -> peak %.2f at %.2f rev -> %.2f mm", V0_mean, V1_mean, W0_mean, WP_max_y, WP_pos_max_y, W1_mean)

set terminal pngcairo size 1000,1150 font ",11"
set output outdir.'/collective_step.png'
set multiplot layout 4,1 margins 0.11,0.97,0.06,0.90 spacing 0,0.015 \
    title "Scenario a: hover, collective step 8 -> 9 deg at 10 rev (rate-limited, 50 deg/s); 1050 rpm, 60 steps/rev, float build"
set grid
set xrange [x0:x1]
set mxtics 2
set key right bottom opaque box
set arrow 1 from step_rev, graph 0 to step_rev, graph 1 nohead dt 2 lw 1.5 lc rgb "gray40" front

# 1: root pitch, with the time axis in seconds on top
set x2range [x0 / rev_hz : x1 / rev_hz]
set x2tics 0.1 format "%.1f"
set mx2tics 2
set x2label "time after the IC [s]"
set format x ""
set ylabel "root pitch, blade 1 [deg]"
set yrange [7.8:9.2]
set label 1 sprintf("collective step at %g rev (t = %.3f s), 20 ms ramp", step_rev, step_rev / rev_hz) at step_rev + 0.6, 8.5 left front
plot f using (rev(column("step"))):(column("pitch1_deg")) with lines lw 2 lc rgb "black" title "pitch1"
unset label 1
unset x2tics
unset x2label

# 2: tip flap deflection of blade 1
set ylabel "tip flap w, blade 1 [mm]"
set yrange [*:*]
set label 2 sprintf("%.1f mm -> peak %.1f mm (%.2f rev) -> %.1f mm", W0_mean, WP_max_y, WP_pos_max_y, W1_mean) at graph 0.98, graph 0.88 right front
plot f using (rev(column("step"))):(1e3 * column("tip_flap1_m")) with lines lw 2 lc rgb "#0060ad" title "blade 1 tip flap (up +, from the precone line)"
unset label 2

# 3: thrust: the aerodynamic (blade-element) thrust and the balance Fz
set ylabel "thrust, F_z [N]"
set label 3 sprintf("aerodynamic T: %.0f N -> peak %.0f N (%.2f rev) -> %.0f N (mean of the last 5 rev of %g)", T0_mean, TP_max_y, TP_pos_max_y, T1_mean, nrev) at graph 0.98, graph 0.92 right front
set label 5 sprintf("balance F_z: %.0f N -> peak %.0f N (%.2f rev) -> %.0f N", Z0_mean, ZP_max_y, ZP_pos_max_y, Z1_mean) at graph 0.98, graph 0.83 right front
set yrange [3000:5100]
plot f using (rev(column("step"))):(column("fz_N")) with lines lw 3 lc rgb "#92c5de" title "balance F_z (column fz\\_N): T minus the blades' flap inertia", \
     f using (rev(column("step"))):(column("thrust_N")) with lines lw 1.5 lc rgb "#dd181f" title "aerodynamic thrust T (column thrust\\_N): drives the inflow", \
     T1_mean with lines dt 3 lw 1.5 lc rgb "gray30" title "settled mean of T"
unset label 3
unset label 5
set yrange [*:*]

# 4: inflow
set format x "%g"
set xlabel "revolutions after the IC (blade 1 azimuth / 360 deg)"
set ylabel "induced velocity [m/s]"
set label 4 sprintf("v_0: %.2f -> %.2f m/s, ratio %.3f (momentum theory: (T_1/T_0)^{1/2} = %.3f)", V0_mean, V1_mean, V1_mean / V0_mean, sqrt(T1_mean / T0_mean)) at graph 0.98, graph 0.5 right front
# K: the momentum factor of the hover inflow shape (firmware/inflow/inflow.h),
# T = 2 rho A K v0^2 in the steady state before the step
K = T0_mean / (2 * rho * A * V0_mean**2)
plot f using (rev(column("step"))):(column("thrust_N") / (2 * rho * A * K * column("v0_m_s"))) with lines lw 1 lc rgb "#a0a0a0" title sprintf("filter input v_{qs} = T / (2 rho A K v_0), T the aerodynamic thrust, K = %.3f", K), \
     f using (rev(column("step"))):(column("v0_m_s")) with lines lw 2.5 lc rgb "#009e73" title "mean induced velocity v_0 (tau = 0.1 s)"
unset multiplot
