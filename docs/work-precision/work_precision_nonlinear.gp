set terminal pngcairo size 1000,650 noenhanced font 'Sans,10'
set output '/work/main/docs/work-precision/work_precision_nonlinear.png'
set title 'Work-precision: nonlinear critical speed (short variant, 60 m/s down; read in 0.05 m/s steps)'
set xlabel 'wall time [s]'
set ylabel 'nonlinear critical speed [m/s]'
set grid
set key below
set datafile separator ','
set logscale x
set datafile missing 'nan'

plot '/work/main/docs/work-precision/work_precision.csv' skip 1 using ((strcol(1) eq 'nonlinear' && strcol(2) eq 'reference' && strcol(3) eq 'bdf' && abs($7 - 1) < 1e-9 && abs($6 / 1e-12 - 1) < 1e-6 && $16 == 1) ? $8 : 1/0):12 with points pt 6 ps 2 title 'reference bdf (tight: the reference)', \
     '/work/main/docs/work-precision/work_precision.csv' skip 1 using ((strcol(1) eq 'nonlinear' && strcol(2) eq 'reference' && strcol(3) eq 'bdf' && abs($7 - 1) < 1e-9 && abs($6 / 1e-09 - 1) < 1e-6 && $16 == 0) ? $8 : 1/0):12 with linespoints pt 7 title 'reference bdf', \
     '/work/main/docs/work-precision/work_precision.csv' skip 1 using ((strcol(1) eq 'nonlinear' && strcol(2) eq 'reference' && strcol(3) eq 'bdf' && abs($7 - 30) < 1e-9 && abs($6 / 1e-09 - 1) < 1e-6 && $16 == 0) ? $8 : 1/0):12 with linespoints pt 7 title 'reference bdf rate x30', \
     '/work/main/docs/work-precision/work_precision.csv' skip 1 using ((strcol(1) eq 'nonlinear' && strcol(2) eq 'reference' && strcol(3) eq 'bdf' && abs($7 - 100) < 1e-9 && abs($6 / 1e-09 - 1) < 1e-6 && $16 == 0) ? $8 : 1/0):12 with linespoints pt 7 title 'reference bdf rate x100', \
     '/work/main/docs/work-precision/work_precision.csv' skip 1 using ((strcol(1) eq 'nonlinear' && strcol(2) eq 'reference' && strcol(3) eq 'bdf' && abs($7 - 300) < 1e-9 && abs($6 / 1e-09 - 1) < 1e-6 && $16 == 0) ? $8 : 1/0):12 with linespoints pt 7 title 'reference bdf rate x300', \
     '/work/main/docs/work-precision/work_precision.csv' skip 1 using ((strcol(1) eq 'nonlinear' && strcol(2) eq 'reference' && strcol(3) eq 'erk' && abs($7 - 100) < 1e-9 && abs($6 / 1e-09 - 1) < 1e-6 && $16 == 0) ? $8 : 1/0):12 with linespoints pt 5 lw 2 title 'reference erk rate x100', \
     '/work/main/docs/work-precision/work_precision.csv' skip 1 using ((strcol(1) eq 'nonlinear' && strcol(2) eq 'reference' && strcol(3) eq 'erk' && abs($7 - 100) < 1e-9 && abs($6 / 1e-08 - 1) < 1e-6 && $16 == 0) ? $8 : 1/0):12 with linespoints pt 5 lw 2 title 'reference erk rate x100 atol 1e-8', \
     '/work/main/docs/work-precision/work_precision.csv' skip 1 using ((strcol(1) eq 'nonlinear' && strcol(2) eq 'reference' && strcol(3) eq 'erk3' && abs($7 - 100) < 1e-9 && abs($6 / ($5 * 0.100000) - 1) < 1e-6 && $16 == 0) ? $8 : 1/0):12 with linespoints pt 5 lw 2 title 'reference erk3 rate x100 atol rtol/10', \
     '/work/main/docs/work-precision/work_precision.csv' skip 1 using ((strcol(1) eq 'nonlinear' && strcol(2) eq 'multibody' && strcol(3) eq 'rk-merson' && abs($7 - 1) < 1e-9 && abs($6 / 1e-09 - 1) < 1e-6 && $16 == 1) ? $8 : 1/0):12 with points pt 6 ps 2 title 'multibody rk-merson (tight: the reference)', \
     '/work/main/docs/work-precision/work_precision.csv' skip 1 using ((strcol(1) eq 'nonlinear' && strcol(2) eq 'multibody' && strcol(3) eq 'erk4' && abs($7 - 100) < 1e-9 && abs($6 / ($5 * 0.100000) - 1) < 1e-6 && $16 == 0) ? $8 : 1/0):12 with linespoints pt 5 lw 2 title 'multibody erk4 rate x100 atol rtol/10', \
     '/work/main/docs/work-precision/work_precision.csv' skip 1 using ((strcol(1) eq 'nonlinear' && strcol(2) eq 'multibody' && strcol(3) eq 'erk3' && abs($7 - 100) < 1e-9 && abs($6 / ($5 * 0.100000) - 1) < 1e-6 && $16 == 0) ? $8 : 1/0):12 with linespoints pt 5 lw 2 title 'multibody erk3 rate x100 atol rtol/10', \
     '/work/main/docs/work-precision/work_precision.csv' skip 1 using ((strcol(1) eq 'nonlinear' && strcol(2) eq 'multibody' && strcol(3) eq 'rk-merson' && abs($7 - 1) < 1e-9 && abs($6 / 1e-09 - 1) < 1e-6 && $16 == 0) ? $8 : 1/0):12 with linespoints pt 7 title 'multibody rk-merson'

