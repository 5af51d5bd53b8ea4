set terminal pngcairo size 1000,650 noenhanced font 'Sans,10'
set output '/work/main/docs/work-precision/work_precision_cycle.png'
set title 'Work-precision: q1 amplitude of the 130 m/s limit cycle (4 s simulated)'
set xlabel 'wall time [s]'
set ylabel 'relative error of the amplitude [-]'
set grid
set key below
set datafile separator ','
set logscale xy
set format y '%.0e'
set datafile missing 'nan'

plot '/work/main/docs/work-precision/work_precision.csv' skip 1 using ((strcol(1) eq 'cycle' && strcol(2) eq 'reference' && strcol(3) eq 'bdf' && abs($7 - 1) < 1e-9 && abs($6 / 1e-09 - 1) < 1e-6 && $16 == 0) ? $8 : 1/0):13 with linespoints pt 7 title 'reference bdf', \
     '/work/main/docs/work-precision/work_precision.csv' skip 1 using ((strcol(1) eq 'cycle' && strcol(2) eq 'reference' && strcol(3) eq 'bdf' && abs($7 - 30) < 1e-9 && abs($6 / 1e-09 - 1) < 1e-6 && $16 == 0) ? $8 : 1/0):13 with linespoints pt 7 title 'reference bdf rate x30', \
     '/work/main/docs/work-precision/work_precision.csv' skip 1 using ((strcol(1) eq 'cycle' && strcol(2) eq 'reference' && strcol(3) eq 'bdf' && abs($7 - 100) < 1e-9 && abs($6 / 1e-09 - 1) < 1e-6 && $16 == 0) ? $8 : 1/0):13 with linespoints pt 7 title 'reference bdf rate x100', \
     '/work/main/docs/work-precision/work_precision.csv' skip 1 using ((strcol(1) eq 'cycle' && strcol(2) eq 'reference' && strcol(3) eq 'bdf' && abs($7 - 300) < 1e-9 && abs($6 / 1e-09 - 1) < 1e-6 && $16 == 0) ? $8 : 1/0):13 with linespoints pt 7 title 'reference bdf rate x300', \
     '/work/main/docs/work-precision/work_precision.csv' skip 1 using ((strcol(1) eq 'cycle' && strcol(2) eq 'reference' && strcol(3) eq 'sdirk' && abs($7 - 1) < 1e-9 && abs($6 / 1e-09 - 1) < 1e-6 && $16 == 0) ? $8 : 1/0):13 with linespoints pt 7 title 'reference sdirk', \
     '/work/main/docs/work-precision/work_precision.csv' skip 1 using ((strcol(1) eq 'cycle' && strcol(2) eq 'reference' && strcol(3) eq 'sdirk' && abs($7 - 300) < 1e-9 && abs($6 / 1e-09 - 1) < 1e-6 && $16 == 0) ? $8 : 1/0):13 with linespoints pt 7 title 'reference sdirk rate x300', \
     '/work/main/docs/work-precision/work_precision.csv' skip 1 using ((strcol(1) eq 'cycle' && strcol(2) eq 'reference' && strcol(3) eq 'erk' && abs($7 - 100) < 1e-9 && abs($6 / 1e-09 - 1) < 1e-6 && $16 == 0) ? $8 : 1/0):13 with linespoints pt 5 lw 2 title 'reference erk rate x100', \
     '/work/main/docs/work-precision/work_precision.csv' skip 1 using ((strcol(1) eq 'cycle' && strcol(2) eq 'reference' && strcol(3) eq 'erk' && abs($7 - 100) < 1e-9 && abs($6 / 1e-08 - 1) < 1e-6 && $16 == 0) ? $8 : 1/0):13 with linespoints pt 5 lw 2 title 'reference erk rate x100 atol 1e-8', \
     '/work/main/docs/work-precision/work_precision.csv' skip 1 using ((strcol(1) eq 'cycle' && strcol(2) eq 'reference' && strcol(3) eq 'erk' && abs($7 - 1) < 1e-9 && abs($6 / 1e-09 - 1) < 1e-6 && $16 == 0) ? $8 : 1/0):13 with linespoints pt 5 lw 2 title 'reference erk', \
     '/work/main/docs/work-precision/work_precision.csv' skip 1 using ((strcol(1) eq 'cycle' && strcol(2) eq 'reference' && strcol(3) eq 'erk3' && abs($7 - 100) < 1e-9 && abs($6 / ($5 * 0.100000) - 1) < 1e-6 && $16 == 0) ? $8 : 1/0):13 with linespoints pt 5 lw 2 title 'reference erk3 rate x100 atol rtol/10', \
     '/work/main/docs/work-precision/work_precision.csv' skip 1 using ((strcol(1) eq 'cycle' && strcol(2) eq 'reference' && strcol(3) eq 'erk4' && abs($7 - 100) < 1e-9 && abs($6 / ($5 * 0.100000) - 1) < 1e-6 && $16 == 0) ? $8 : 1/0):13 with linespoints pt 5 lw 2 title 'reference erk4 rate x100 atol rtol/10', \
     '/work/main/docs/work-precision/work_precision.csv' skip 1 using ((strcol(1) eq 'cycle' && strcol(2) eq 'multibody' && strcol(3) eq 'erk4' && abs($7 - 100) < 1e-9 && abs($6 / ($5 * 0.100000) - 1) < 1e-6 && $16 == 0) ? $8 : 1/0):13 with linespoints pt 5 lw 2 title 'multibody erk4 rate x100 atol rtol/10', \
     '/work/main/docs/work-precision/work_precision.csv' skip 1 using ((strcol(1) eq 'cycle' && strcol(2) eq 'multibody' && strcol(3) eq 'erk3' && abs($7 - 100) < 1e-9 && abs($6 / ($5 * 0.100000) - 1) < 1e-6 && $16 == 0) ? $8 : 1/0):13 with linespoints pt 5 lw 2 title 'multibody erk3 rate x100 atol rtol/10', \
     '/work/main/docs/work-precision/work_precision.csv' skip 1 using ((strcol(1) eq 'cycle' && strcol(2) eq 'multibody' && strcol(3) eq 'erk' && abs($7 - 100) < 1e-9 && abs($6 / ($5 * 0.010000) - 1) < 1e-6 && $16 == 0) ? $8 : 1/0):13 with linespoints pt 5 lw 2 title 'multibody erk rate x100 atol rtol/100', \
     '/work/main/docs/work-precision/work_precision.csv' skip 1 using ((strcol(1) eq 'cycle' && strcol(2) eq 'multibody' && strcol(3) eq 'rk-merson' && abs($7 - 1) < 1e-9 && abs($6 / 1e-09 - 1) < 1e-6 && $16 == 0) ? $8 : 1/0):13 with linespoints pt 7 title 'multibody rk-merson', \
     '/work/main/docs/work-precision/work_precision.csv' skip 1 using ((strcol(1) eq 'cycle' && strcol(2) eq 'multibody' && strcol(3) eq 'rk3' && abs($7 - 1) < 1e-9 && abs($6 / 1e-09 - 1) < 1e-6 && $16 == 0) ? $8 : 1/0):13 with linespoints pt 7 title 'multibody rk3', \
     '/work/main/docs/work-precision/work_precision.csv' skip 1 using ((strcol(1) eq 'cycle' && strcol(2) eq 'multibody' && strcol(3) eq 'cpodes' && abs($7 - 1) < 1e-9 && abs($6 / 1e-09 - 1) < 1e-6 && $16 == 0) ? $8 : 1/0):13 with linespoints pt 7 title 'multibody cpodes'

