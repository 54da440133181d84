set terminal pngcairo enhanced size 900,700 font 'sans,12' linewidth 1.5
set encoding utf8
if (!exists("out")) out = '/work/main/docs/figures/workprecision-adaptive-output10/workprecision_e_n.png'
set output out
set title 'work-precision, case P1: |e_n - reference|' noenhanced
set xlabel 'CPU time [s]' noenhanced
set ylabel 'error of e_n' noenhanced
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set grid xtics ytics lc rgb '#bbbbbb'
set key below horizontal
plot '/work/main/docs/figures/workprecision-adaptive-output10/workprecision_e_n.dat' index 0 using 1:2 with linespoints pt 7 ps 0.8 lc rgb '#0072b2' title 'arkode' noenhanced, \
     '/work/main/docs/figures/workprecision-adaptive-output10/workprecision_e_n.dat' index 1 using 1:2 with linespoints pt 7 ps 0.8 lc rgb '#d55e00' title 'odeint-adaptive' noenhanced
