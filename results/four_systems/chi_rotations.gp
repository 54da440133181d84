set terminal pngcairo size 900,600 font ',12'
set output 'chi_rotations.png'
set xlabel 'rotations'
set ylabel 'χ (D-type: light against heavy discs)'
set grid
set key below
set title "The four systems: χ against rotations (cf. the study's Figs. 2b and 3b)"
set xrange [0:520]
f(x) = 0
plot 'chi_rotations.dat' index 0 using 1:2 with lines lw 1.5 title 'S-type (seed 1)', 'chi_rotations.dat' index 1 using 1:2 with lines lw 1.5 title 'S-type literal (seed 1)', 'chi_rotations.dat' index 2 using 1:2 with lines lw 1.5 title 'D-type (seed 1)', 'chi_rotations.dat' index 3 using 1:2 with lines lw 1.5 title 'D-type literal (seed 1)', 'chi_rotations.dat' index 4 using 1:2 with lines lw 1.5 title 'S+D (seed 1)', 'chi_rotations.dat' index 5 using 1:2 with lines lw 1.5 title 'S−D (seed 1)', '+' using (500):(0.3733) every ::0::0 with points pt 7 ps 1.8 lc 1 title 'the study, S-type, 500 rotations', '+' using (500):(0.9576) every ::0::0 with points pt 7 ps 1.8 lc 3 title 'the study, D-type, 500 rotations', f(x) with lines dt 2 lc 'black' notitle
