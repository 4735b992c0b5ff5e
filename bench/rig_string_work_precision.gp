# Work-precision plot of the rig-level integrator comparison (bench/README.md, "Elastic drill string
# in the rig"): relative crown-block heave error against CPU time, one series per integrator and
# string model, from the `heavesim compare` CSVs in bench/results/rig_string/.
# Run from the repository root: gnuplot bench/rig_string_work_precision.gp
set datafile separator ','
set terminal pngcairo size 1000,650
set output 'docs/rig_string_work_precision.png'
set logscale xy
set format y '%.0e'
set grid
set key outside right noenhanced
set title 'rig with the 12,000 m string, 60 s: crown-block heave error vs CPU time (loaded 2-core machine)' noenhanced
set xlabel 'CPU time (s)'
set ylabel 'max |crown heave error| / max |crown heave| (-)'
d = 'bench/results/rig_string/'
cases = 'rigid n100 n400 n1600'
methods = 'rk4 cvode-adams cvode-bdf cvode-bdf-klu'
sel(name) = (strcol(1) eq name) ? $16 : 1/0
set yrange [1e-9:1e-2]
# colour: integrator; point type: string model / N
# IDA runs (dense and KLU) are in separate files ida_<case>.csv
plot for [i=1:4] for [j=1:4] d.word(cases, i).'.csv' every ::1 using (sel(word(methods, j))):5 \
     with linespoints lc j pt (2 * i + 3) ps 1.3 title word(cases, i).' '.word(methods, j), \
     for [i=1:4] for [j=1:2] d.'ida_'.word(cases, i).'.csv' every ::1 using (sel(word('ida ida-klu', j))):5 \
     with linespoints lc (6 + j) pt (2 * i + 3) ps 1.3 title word(cases, i).' '.word('ida ida-klu', j)
