/* plot.h - `rotorctl plot`: a CSV log as a PNG through gnuplot
 * (docs/ROTORCTL.md, "Plot"). */
#ifndef RTROTOR_ROTORCTL_PLOT_H
#define RTROTOR_ROTORCTL_PLOT_H

/* argv[0] = "plot": [--dry-run] LOG.csv OUT.png XCOL YCOL [YCOL...].
 * Exit status: 0 plotted, 1 gnuplot failed, 2 refused (usage, a column
 * that is not there, a cell that is not a number). */
int plot_main(int argc, char **argv);

#endif
