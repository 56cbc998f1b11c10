# gnuplot script for `make aero-plot AIRFOIL=file.c81` (sets datadir, outdir,
# airfoil): the imported C81 polars, c_l, c_d, c_m against alpha at each Mach
# number of each table (c81_polars.png), and the Mach-number table c_z built
# from them (c81_cz_tables.png). Data from aerotab --c81 FILE --polar / --plot-data.
polar = datadir.'/c81_polar.dat'
# the file name as literal text in enhanced-mode titles (no subscripts)
esc(s) = strstrt(s, "_") ? s[1:strstrt(s, "_") - 1]."\\_".esc(s[strstrt(s, "_") + 1:]) : s
name = esc(airfoil)
counts = system("awk 'NR == 1 { print $3, $4, $5; exit }' ".polar)
nl = int(word(counts, 1)); nd = int(word(counts, 2)); nm = int(word(counts, 3))
set terminal pngcairo size 1100,1500 font ",10"
set output outdir.'/c81_polars.png'
set multiplot layout 3,1 title "C81 airfoil tables ".name.": the file's breakpoints, joined as aerotab interpolates (linear in alpha); colour: Mach number"
set xlabel "alpha [deg]"
set xrange [-180:180]
set xtics 30
set grid
set palette rgb 33,13,10
set cblabel "M"
mmax = real(system("awk '!/^#/ && NF == 3 && $3 > m { m = $3 } END { print m + 0 }' ".polar))
set cbrange [0:(mmax > 0.1 ? mmax : 0.1)]
set ylabel "c_l"
plot for [i=0:nl-1] polar index i using 1:2:3 with linespoints pt 7 ps 0.3 lc palette notitle
set ylabel "c_d"
plot for [i=nl:nl+nd-1] polar index i using 1:2:3 with linespoints pt 7 ps 0.3 lc palette notitle
set ylabel "c_m"
plot for [i=nl+nd:nl+nd+nm-1] polar index i using 1:2:3 with linespoints pt 7 ps 0.3 lc palette notitle
unset multiplot
# c81_cz.dat blocks: Ma_x = -0.15 -0.05 0.0 0.1 0.3 0.5 0.7 0.9 -0.1 0.05
set terminal pngcairo size 1100,750 font ",11"
set output outdir.'/c81_cz_tables.png'
set title "Mach-number table c_z(Ma_x, Ma_z) = M^2 (c_l cos a + c_d sin a) from ".name."\nlines: bilinear table (dx 0.01, dz 0.0025); points: the C81 tables interpolated directly"
set xlabel "Ma_z (normal to chord)"
set ylabel "c_z"
set xrange [-0.1:0.16]
set xtics auto
set key inside left top
plot for [i=0:7] datadir.'/c81_cz.dat' index i using 2:3 with lines lw 2 title sprintf("Ma_x = %s", word("-0.15 -0.05 0.0 0.1 0.3 0.5 0.7 0.9", i+1)), \
     for [i=0:7] datadir.'/c81_cz.dat' index i every 12 using 2:4 with points pt 7 ps 0.5 lc rgb "black" notitle
