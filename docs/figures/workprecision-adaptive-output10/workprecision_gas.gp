set terminal pngcairo enhanced size 900,700 font 'sans,12' linewidth 1.5
set encoding utf8
if (!exists("out")) out = '/work/main/docs/figures/workprecision-adaptive-output10/workprecision_gas.png'
set output out
set title 'work-precision, granular gas, 300 discs, 1 ms' noenhanced
set xlabel 'CPU time [s]' noenhanced
set ylabel 'RMS position error / r_small' noenhanced
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set grid xtics ytics lc rgb '#bbbbbb'
set key below horizontal
plot '/work/main/docs/figures/workprecision-adaptive-output10/workprecision_gas.dat' index 0 using 1:2 with linespoints pt 7 ps 0.8 lc rgb '#0072b2' title 'arkode' noenhanced, \
     '/work/main/docs/figures/workprecision-adaptive-output10/workprecision_gas.dat' index 1 using 1:2 with linespoints pt 7 ps 0.8 lc rgb '#d55e00' title 'odeint-adaptive' noenhanced
