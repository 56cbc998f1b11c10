# harmonic.gp - loaded by the figure scripts: harmonic(file, expr, n, name)
# sets <name>_amp, <name>_phase (deg) and, for n = 0, <name>_amp = the mean,
# of the expression expr (a string of gnuplot using-syntax, e.g.
# 'column("fz_N")') over the last revolution of the run (steps > last_from),
# with the blade-1 azimuth column psi_deg (deg):
#     x = a_0 + sum a_n cos(n psi) + b_n sin(n psi),  amp = sqrt(a_n^2 + b_n^2),
#     x_n = amp cos(n psi - phase)
# Exact for a periodic signal sampled at spr points per revolution.
harmonic(file, expr, n, name) = sprintf( \
  'stats "%s" using (column("step") > last_from ? (%s) * cos(%d * column("psi_deg") * pi / 180) : NaN) name "H_A" nooutput; ' . \
  'stats "%s" using (column("step") > last_from ? (%s) * sin(%d * column("psi_deg") * pi / 180) : NaN) name "H_B" nooutput; ' . \
  '%s_a = (%d == 0 ? 1 : 2) * H_A_mean; %s_b = (%d == 0 ? 0 : 2) * H_B_mean; ' . \
  '%s_amp = (%d == 0 ? %s_a : sqrt(%s_a**2 + %s_b**2)); %s_phase = atan2(%s_b, %s_a) * 180 / pi', \
  file, expr, n, file, expr, n, name, n, name, n, name, n, name, name, name, name, name, name)
