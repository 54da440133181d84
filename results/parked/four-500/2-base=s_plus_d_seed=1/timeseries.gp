# drumdem time series: h_p, omega_p, chi from /work/runs/four-100/points/06-base=s_plus_d_seed=1/timeseries.csv
set terminal pngcairo enhanced size 900,1050 font 'sans,12' linewidth 1.5
set encoding utf8
if (!exists("out")) out = '/work/runs/four-100/points/06-base=s_plus_d_seed=1/timeseries.png'
set output out
set datafile separator ','
set grid
set key outside top center horizontal
set lmargin 12
set rmargin 12
set multiplot layout 3,1
set format x ''
unset xlabel
set ylabel 'h_p [mm] (distance from wall)'
plot '/work/runs/four-100/points/06-base=s_plus_d_seed=1/timeseries.csv' skip 1 using 2:($5*1000) axes x1y1 with lines lc rgb '#0072b2' dt 1 title 'big' noenhanced, \
     '/work/runs/four-100/points/06-base=s_plus_d_seed=1/timeseries.csv' skip 1 using 2:($10*1000) axes x1y1 with lines lc rgb '#d55e00' dt 1 title 'small' noenhanced
set ylabel 'ω_p spin [rad/s]'
set ytics nomirror
set y2tics
set y2label 'orbital ω about centre [rad/s] (dashed)'
plot '/work/runs/four-100/points/06-base=s_plus_d_seed=1/timeseries.csv' skip 1 using 2:($6) axes x1y1 with lines lc rgb '#0072b2' dt 1 title 'big spin' noenhanced, \
     '/work/runs/four-100/points/06-base=s_plus_d_seed=1/timeseries.csv' skip 1 using 2:($7) axes x1y2 with lines lc rgb '#0072b2' dt 2 title 'big orbital' noenhanced, \
     '/work/runs/four-100/points/06-base=s_plus_d_seed=1/timeseries.csv' skip 1 using 2:($11) axes x1y1 with lines lc rgb '#d55e00' dt 1 title 'small spin' noenhanced, \
     '/work/runs/four-100/points/06-base=s_plus_d_seed=1/timeseries.csv' skip 1 using 2:($12) axes x1y2 with lines lc rgb '#d55e00' dt 2 title 'small orbital' noenhanced
unset y2tics
unset y2label
set ytics mirror
set ylabel 'χ = 2(h_b − h_s)/(h_b + h_s)'
set format x '%g'
set xlabel 'rotations'
plot '/work/runs/four-100/points/06-base=s_plus_d_seed=1/timeseries.csv' skip 1 using 2:($3) axes x1y1 with lines lc rgb '#000000' dt 1 title 'χ  (> 0: big inside)' noenhanced, \
     0 with lines lc rgb '#999999' dt 3 notitle
unset multiplot
