set terminal pngcairo enhanced size 900,700 font 'sans,12' linewidth 1.5
set encoding utf8
if (!exists("out")) out = '/tmp/wp/workprecision_e_n.png'
set output out
set title 'work-precision, case P1: |e_n - reference|' noenhanced
set xlabel 'CPU time [s]' noenhanced
set ylabel 'error of e_n' noenhanced
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set grid xtics ytics lc rgb '#bbbbbb'
set key below horizontal
plot '/tmp/wp/workprecision_e_n.dat' index 0 using 1:2 with linespoints pt 7 ps 0.8 lc rgb '#0072b2' title 'verlet' noenhanced, \
     '/tmp/wp/workprecision_e_n.dat' index 1 using 1:2 with linespoints pt 7 ps 0.8 lc rgb '#d55e00' title 'gear5' noenhanced, \
     '/tmp/wp/workprecision_e_n.dat' index 2 using 1:2 with linespoints pt 7 ps 0.8 lc rgb '#009e73' title 'gear6' noenhanced, \
     '/tmp/wp/workprecision_e_n.dat' index 3 using 1:2 with linespoints pt 7 ps 0.8 lc rgb '#cc79a7' title 'arkode' noenhanced, \
     '/tmp/wp/workprecision_e_n.dat' index 4 using 1:2 with linespoints pt 7 ps 0.8 lc rgb '#e69f00' title 'arkode-fixed' noenhanced, \
     '/tmp/wp/workprecision_e_n.dat' index 5 using 1:2 with linespoints pt 7 ps 0.8 lc rgb '#56b4e9' title 'odeint-rkn' noenhanced, \
     '/tmp/wp/workprecision_e_n.dat' index 6 using 1:2 with linespoints pt 7 ps 0.8 lc rgb '#000000' title 'odeint-adaptive' noenhanced
