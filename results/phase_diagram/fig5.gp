set terminal pngcairo size 900,600 font ',12'
set output 'fig5.png'
set xlabel 'ρ_b/ρ_s'
set ylabel 'χ (mean over seeds, ± error)'
set grid
set title "Segregation index against the density ratio (cf. the study's Fig. 5)"
set key top right
set xrange [0:4.5]
f(x) = 0
plot 'phase_diagram.dat' index 0 using 2:3:4 with yerrorlines pt 7 title 'r_b/r_s = 1.25', 'phase_diagram.dat' index 1 using 2:3:4 with yerrorlines pt 7 title 'r_b/r_s = 1.5', 'phase_diagram.dat' index 2 using 2:3:4 with yerrorlines pt 7 title 'r_b/r_s = 1.75', 'phase_diagram.dat' index 3 using 2:3:4 with yerrorlines pt 7 title 'r_b/r_s = 2', f(x) with lines dt 2 lc 'black' notitle
