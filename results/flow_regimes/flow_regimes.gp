# python3 scripts/flow_regimes_plot.py results/flow_regimes/flow_regimes.png results/flow_regimes/sweep.json results/flow_regimes_fine/sweep.json
set terminal pngcairo enhanced size 900,600 font 'sans,12' linewidth 1.5
set encoding utf8
set output 'flow_regimes.png'
set grid
set key outside right
set title 'Flow regimes of the S-type system (9 rates)'
set xlabel 'rotation rate [rpm]'
set ylabel 'fraction of the discs, χ, orbital ω / Ω'
set yrange [-0.2:1.05]
set offsets graph 0.03, graph 0.03, 0, 0
plot 'flow_regimes.dat' using 1:3:4 with yerrorlines lc rgb '#2ca02c' pt 7 title 'with the drum', \
     'flow_regimes.dat' using 1:5:6 with yerrorlines lc rgb '#ff7f0e' pt 5 title 'free flight', \
     'flow_regimes.dat' using 1:7:8 with yerrorlines lc rgb '#1f77b4' pt 9 title 'χ', \
     'flow_regimes.dat' using 1:9 with linespoints lc rgb '#d62728' dt 2 pt 6 title 'orbital ω_b / Ω', \
     'flow_regimes.dat' using 1:10 with linespoints lc rgb '#9467bd' dt 2 pt 4 title 'orbital ω_s / Ω'
