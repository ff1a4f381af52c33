# Convergence of the identified k (Sec. III-D, like the paper's Fig. 5) from `mav sysid --csv`:
#   gnuplot -e "csv='sysid.csv'; png='docs/sysid_convergence.png'" deploy/sysid/convergence.gp
# Each panel: estimate / truth with its 3-sigma band; the truth from the physical vehicle (Eqs. 16-18).
if (!exists("csv")) csv = 'sysid.csv'
if (!exists("png")) png = 'sysid_convergence.png'
set terminal pngcairo size 1100,800 font ",10"
set output png
set multiplot layout 2,2 title "Identification of k = [k_{wx} k_{wy} k_{wz} k_T] (FireFly, simulated excitation)"
set grid
set xlabel "time since rest period (s)"
set ylabel "estimate / truth"
set yrange [0.9:1.1]
# columns: 1 t, 2-5 k, 6-9 sigma, 10-13 truth
do for [i=0:3] {
  name = word("k_{wx} k_{wy} k_{wz} k_T", i + 1)
  set title name
  plot csv using 1:((column(2+i) - 3*column(6+i))/column(10+i)):((column(2+i) + 3*column(6+i))/column(10+i)) with filledcurves \
         fillcolor rgb "#cce0ff" title "3 sigma", \
       csv using 1:(column(2+i)/column(10+i)) with lines lw 2 lc rgb "#0050c0" title "estimate", \
       1.03 with lines dt 2 lc rgb "gray" title "+-3 %", 0.97 with lines dt 2 lc rgb "gray" notitle, \
       1 with lines lc rgb "black" notitle
}
unset multiplot
