set terminal pngcairo size 900,600 font ',12'
set output 'fig6.png'
set xlabel 'ρ_b/ρ_s'
set ylabel 'r_b/r_s'
set grid
set xrange [0:4.5]
set yrange [1.1:2.15]
set title "BNE (▲), RBNE (▼), undecided (○) and the χ = 0 boundary (cf. the study's Fig. 6)"
set key outside bottom center horizontal
plot 'phase_diagram.dat' using 2:($6 == 1 ? $1 : 1/0) with points pt 9 ps 2.5 lc 'red' title 'BNE', \
     '' using 2:($6 == -1 ? $1 : 1/0) with points pt 11 ps 2.5 lc 'blue' title 'RBNE', \
     '' using 2:($6 == 0 ? $1 : 1/0) with points pt 6 ps 2.5 lc 'gray40' title 'undecided', \
     'phase_boundary.dat' using 2:1:3 with xerrorlines pt 7 lc 'black' title 'χ = 0 (interpolated)'
